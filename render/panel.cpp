#include "render/panel.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace saw {

Image composePanel(const std::vector<Image>& images, const PanelOptions& o, TextOverlay& text) {
  if (images.empty()) throw std::invalid_argument("panel: no images");
  if (o.columns < 1) throw std::invalid_argument("panel: columns must be at least 1");
  // Grid geometry from the largest input.
  int cellW = 0, cellH = 0;
  for (const Image& img : images) {
    cellW = std::max(cellW, img.width);
    cellH = std::max(cellH, img.height);
  }
  const int n = static_cast<int>(images.size());
  const int cols = std::min(o.columns, n), rows = (n + cols - 1) / cols;
  Image out(cols * cellW + (cols + 1) * o.gap, rows * cellH + (rows + 1) * o.gap);
  const int letterSize = o.letterSize > 0 ? o.letterSize : std::max(10, cellH * 7 / 100);

  for (int i = 0; i < n; ++i) {
    const int x = o.gap + (i % cols) * (cellW + o.gap), y = o.gap + (i / cols) * (cellH + o.gap);
    const Image& img = images[static_cast<std::size_t>(i)];
    out.paste(img, x + (cellW - img.width) / 2, y + (cellH - img.height) / 2);
    if (!o.letters) continue;
    // The letter on a white tab so that it reads over any background.
    std::string letter = "(a)";
    letter[1] = static_cast<char>('a' + i % 26);
    const int pad = letterSize / 4;
    const int w = text.measure(letter, letterSize), h = text.lineHeight(letterSize);
    out.fillRect(x, y, x + w + 2 * pad, y + h + pad, {255, 255, 255}, 0.85f);
    text.draw(out, x + pad, y + pad / 2, letter, letterSize, {0, 0, 0});
  }
  return out;
}

}  // namespace saw
