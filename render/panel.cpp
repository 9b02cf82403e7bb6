#include "render/panel.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace saw {

Image composePanel(const std::vector<Image>& images, const PanelOptions& o, TextOverlay& text, PanelLayout* layout) {
  if (images.empty()) throw std::invalid_argument("panel: no images");
  if (o.columns < 1) throw std::invalid_argument("panel: columns must be at least 1");
  if (!o.labels.empty() && o.labels.size() != images.size())
    throw std::invalid_argument("panel: " + std::to_string(o.labels.size()) + " labels for " +
                                std::to_string(images.size()) + " images");
  // Grid geometry from the largest input, plus the label band above each cell when there is text.
  int cellW = 0, cellH = 0;
  for (const Image& img : images) {
    cellW = std::max(cellW, img.width);
    cellH = std::max(cellH, img.height);
  }
  bool anyText = o.letters;
  for (const std::string& l : o.labels) anyText |= !l.empty();
  const int letterSize = o.letterSize > 0 ? o.letterSize : std::max(10, cellH * 6 / 100);
  const int pad = letterSize / 4;
  const int band = anyText ? text.lineHeight(letterSize) + pad : 0;
  const int n = static_cast<int>(images.size());
  const int cols = std::min(o.columns, n), rows = (n + cols - 1) / cols;
  Image out(cols * cellW + (cols + 1) * o.gap, rows * (cellH + band) + (rows + 1) * o.gap);
  if (layout) *layout = {};

  for (int i = 0; i < n; ++i) {
    const int x = o.gap + (i % cols) * (cellW + o.gap), y = o.gap + (i / cols) * (cellH + band + o.gap);
    const Image& img = images[static_cast<std::size_t>(i)];
    const int ix = x + (cellW - img.width) / 2, iy = y + band + (cellH - img.height) / 2;
    out.paste(img, ix, iy);
    if (layout) layout->images.push_back({ix, iy, ix + img.width, iy + img.height});
    // The band: "(a) label", shrunk until it fits the cell's width.
    std::string caption;
    if (o.letters) caption = std::string("(") + static_cast<char>('a' + i % 26) + ")";
    if (!o.labels.empty() && !o.labels[static_cast<std::size_t>(i)].empty())
      caption += (caption.empty() ? "" : "  ") + o.labels[static_cast<std::size_t>(i)];
    int size = letterSize;
    while (size > 6 && text.measure(caption, size) > cellW - 2 * pad) --size;
    const int w = caption.empty() ? 0 : text.measure(caption, size);
    if (w > 0) text.draw(out, x + pad, y + (band - text.lineHeight(size)) / 2, caption, size, {0, 0, 0});
    if (layout) layout->texts.push_back({x + pad, y, x + pad + w, y + band});
  }
  return out;
}

}  // namespace saw
