#include "render/render_bench.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "render/frame_annotations.h"
#include "render/frame_renderer.h"
#include "render/movie_encoder.h"
#include "render/text_overlay.h"
#include "sim/container_geometry.h"

namespace saw {

namespace {

// SplitMix64: a tiny, portable generator, so that bench beds are the same everywhere.
struct SplitMix {
  std::uint64_t s;
  double uniform() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
};

struct BenchResult {
  int beads = 0;
  double renderFps = 0, encodeFps = 0;
};

std::vector<Sample> fakeSeries(Real duration) {
  std::vector<Sample> s;
  for (int i = 0; i <= 200; ++i) {
    Sample x;
    x.t = duration * i / 200.0;
    x.q = 60 * (1 - std::exp(-x.t / 2));
    s.push_back(x);
  }
  return s;
}

// Frames per second of `frames` renders (after two warm-up frames), optionally encoding each.
double measure(FrameRenderer& r, TextOverlay* text, FrameView view, int frames, MovieEncoder* movie) {
  AnnotationOptions a;
  a.insetTimeSpan = 5;
  for (int i = 0; i < 2; ++i) r.render(view);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) {
    view.time = i / 30.0;
    view.containerOffset = {-5e-3 * std::cos(2 * kPi * 15 * view.time), 0};
    Image img = r.render(view);
    if (text) annotateFrame(img, view, *text, a);
    if (movie) movie->addFrame(img, i);
  }
  if (movie) movie->finish();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return frames / s;
}

}  // namespace

ParticleState benchBed(const Scene& scene, int n, std::uint64_t seed) {
  SplitMix rng{seed};
  const Container& c = scene.container;
  const Real d0 = scene.species.empty() ? 6e-3 : scene.species[0].diameter;
  // Shrink the beads when n of them would fill more than ~70 % of the cell.
  const Real area = c.length() * (c.height - c.toothHeight);
  const Real d = std::min(d0, std::sqrt(0.7 * area / (n * 0.866)));
  ParticleState s;
  const int perRow = std::max(1, static_cast<int>(c.length() / d) - 1);
  for (int i = 0; i < n; ++i) {
    const int row = i / perRow, col = i % perRow;
    s.x.push_back((col + 0.75 + 0.5 * (row % 2)) * d + 0.1 * d * (rng.uniform() - 0.5));
    s.y.push_back(c.toothHeight + (row + 0.5) * d * 0.866 + 0.1 * d * (rng.uniform() - 0.5));
    s.z.push_back(0.5 * c.gap);
    s.radius.push_back(0.5 * d);
    s.species.push_back(scene.species.size() > 1 && rng.uniform() < 0.5 ? 1 : 0);
    s.id.push_back(i);
  }
  return s;
}

int runRenderBench(bool json) {
  Scene scene = paperDefaultScene();
  scene.name = "bench";
  const ContainerOutline outline = buildOutline(scene, 0);
  const std::vector<Sample> series = fakeSeries(5);
  const std::string moviePath = (std::filesystem::temp_directory_path() / "sawtooth_bench_render.mp4").string();
  std::vector<BenchResult> results;
  std::vector<std::pair<int, double>> supersampling;
  std::string rendererName, codec;
  // The scratch movie goes also when a measurement throws (main reports the error).
  struct RemoveOnExit {
    const std::string& path;
    ~RemoveOnExit() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  } removeMovie{moviePath};
  TextOverlay text;
  FrameStyle style = FrameStyle::fromScene(scene);
  FrameRenderer renderer(style);
  rendererName = renderer.rendererName();
  // Render alone and render + encode, per bead count.
  for (int n : {500, 2000, 8000}) {
    const ParticleState bed = benchBed(scene, n, 42);
    FrameView view = frameViewOf(bed, scene, outline, 0);
    view.series = series;
    BenchResult r;
    r.beads = n;
    r.renderFps = measure(renderer, &text, view, 40, nullptr);
    MovieSettings m;
    MovieEncoder movie(moviePath, m);
    codec = movie.codecName();
    r.encodeFps = measure(renderer, &text, view, 40, &movie);
    results.push_back(r);
  }
  // Anti-aliasing cost: supersampling factors at 2000 beads, render alone.
  const ParticleState bed = benchBed(scene, 2000, 42);
  for (int ss : {1, 2, 3}) {
    FrameStyle st = style;
    st.supersample = ss;
    FrameRenderer r(st);
    supersampling.emplace_back(ss, measure(r, nullptr, frameViewOf(bed, scene, outline, 0), 20, nullptr));
  }


  if (json) {
    std::printf("{\"renderer\": \"%s\", \"codec\": \"%s\", \"width\": 1280, \"height\": 720, \"supersample\": 2, "
                "\"results\": [",
                rendererName.c_str(), codec.c_str());
    for (std::size_t i = 0; i < results.size(); ++i)
      std::printf("%s{\"beads\": %d, \"render_fps\": %.2f, \"render_encode_fps\": %.2f}", i ? ", " : "",
                  results[i].beads, results[i].renderFps, results[i].encodeFps);
    std::printf("], \"supersampling_2000_beads\": [");
    for (std::size_t i = 0; i < supersampling.size(); ++i)
      std::printf("%s{\"factor\": %d, \"render_fps\": %.2f}", i ? ", " : "", supersampling[i].first,
                  supersampling[i].second);
    std::printf("]}\n");
    return 0;
  }
  std::printf("bench-render: 1280x720, supersample 2, %s, encoder %s\n", rendererName.c_str(), codec.c_str());
  std::printf("%8s %14s %20s\n", "beads", "render [fps]", "render+encode [fps]");
  for (const BenchResult& r : results) std::printf("%8d %14.1f %20.1f\n", r.beads, r.renderFps, r.encodeFps);
  std::printf("supersampling at 2000 beads, render alone:");
  for (const auto& [ss, fps] : supersampling) std::printf("  %dx: %.1f fps", ss, fps);
  std::printf("\n");
  return 0;
}

}  // namespace saw
