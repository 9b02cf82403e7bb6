// paraviewState: the state file's proxies, each with the few properties that differ from ParaView's
// defaults, and the collections that name them in ParaView's pipeline browser.
#include "app/trajectory/paraview_state.h"

#include <algorithm>
#include <charconv>
#include <initializer_list>
#include <vector>

#include "app/trajectory/vtk_polydata.h"
#include "sim/frame_view.h"

namespace saw {

namespace {

// Proxy ids; any distinct positive numbers do, ParaView renumbers them on load.
enum Id : int {
  kTimeKeeper = 1, kAnimation, kTimeCue, kLayout, kView,
  kBeadReader = 10, kContainerFrame, kSpheres, kGlyphTransform, kSphereSource, kCellReader,
  kBeadLook = 20, kCellLook,
};

std::string number(double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

// The properties of one proxy, in ParaView's state XML.
class Props {
 public:
  explicit Props(int id) : id_(std::to_string(id)) {}
  Props& values(const std::string& name, const std::vector<std::string>& v) {
    open(name, v.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      xml_ += "        <Element index=\"" + std::to_string(i) + "\" value=\"" + xmlEscaped(v[i]) + "\"/>\n";
    xml_ += "      </Property>\n";
    return *this;
  }
  Props& value(const std::string& name, const std::string& v) { return values(name, {v}); }
  Props& value(const std::string& name, double v) { return values(name, {number(v)}); }
  Props& vec(const std::string& name, std::initializer_list<double> v) {
    std::vector<std::string> text;
    for (double x : v) text.push_back(number(x));
    return values(name, text);
  }
  Props& colour(const std::string& name, const Rgb& c) { return vec(name, {c.r, c.g, c.b}); }
  // A point array named for a property (ColorArrayName, ScaleArray): ParaView's five-element form.
  Props& pointArray(const std::string& name, const std::string& array) {
    return values(name, {"", "", "", "0", array});
  }
  // References to other proxies; input: an output port (a pipeline connection).
  Props& proxies(const std::string& name, std::initializer_list<int> ids, bool input = false) {
    open(name, ids.size());
    for (int p : ids)
      xml_ += "        <Proxy value=\"" + std::to_string(p) + "\"" + (input ? " output_port=\"0\"" : "") + "/>\n";
    xml_ += "      </Property>\n";
    return *this;
  }
  const std::string& xml() const { return xml_; }

 private:
  void open(const std::string& name, std::size_t n) {
    xml_ += "      <Property name=\"" + name + "\" id=\"" + id_ + "." + name + "\" number_of_elements=\"" +
            std::to_string(n) + "\">\n";
  }
  std::string id_, xml_;
};

std::string proxy(const char* group, const char* type, int id, int servers, const Props& p) {
  return "    <Proxy group=\"" + std::string(group) + "\" type=\"" + type + "\" id=\"" + std::to_string(id) +
         "\" servers=\"" + std::to_string(servers) + "\">\n" + p.xml() + "    </Proxy>\n";
}

struct Item {
  int id;
  std::string name;
};

std::string collection(const std::string& name, const std::vector<Item>& items) {
  std::string xml = "    <ProxyCollection name=\"" + name + "\">\n";
  for (const Item& i : items)
    xml += "      <Item id=\"" + std::to_string(i.id) + "\" name=\"" + xmlEscaped(i.name) + "\"/>\n";
  return xml + "    </ProxyCollection>\n";
}

// ParaView's server flags: 1 data server, 16 client, 20 client + render server, 21 all.
constexpr int kData = 1, kClient = 16, kLayoutServers = 20, kAll = 21;

}  // namespace

std::string paraviewState(const Scene& scene, const std::string& folder, Real lastFrameTime) {
  const FrameLook look = lookOf(scene);
  const Container& c = scene.container;
  const double L = c.length(), H = c.height, G = c.gap;
  // The whole cell in view, centred, with 5 % margin: the parallel scale is half the visible height.
  const double aspect = static_cast<double>(look.width) / std::max(1, look.height);
  const double halfHeight = 1.05 * std::max(0.5 * H, 0.5 * L / aspect);

  std::string xml = "<GenericParaViewApplication>\n  <ServerManagerState version=\"5.11.0\">\n";
  xml += proxy("sources", "PVDReader", kBeadReader, kData, Props(kBeadReader).value("FileName", folder + "/beads.pvd"));
  xml += proxy("filters", "Calculator", kContainerFrame, kData,
               Props(kContainerFrame)
                   .proxies("Input", {kBeadReader}, true)
                   .value("AttributeType", 0)  // point data
                   .value("Function", "container_position")
                   .value("ResultArrayName", "container_position")
                   .value("CoordinateResults", 1));
  xml += proxy("extended_sources", "Transform2", kGlyphTransform, kData, Props(kGlyphTransform));
  xml += proxy("sources", "SphereSource", kSphereSource, kData,
               Props(kSphereSource).value("Radius", 0.5).value("ThetaResolution", 16).value("PhiResolution", 16));
  // A sphere source of radius 0.5 scaled by the diameter: each bead's own size.
  xml += proxy("filters", "Glyph", kSpheres, kData,
               Props(kSpheres)
                   .proxies("Input", {kContainerFrame}, true)
                   .proxies("Source", {kSphereSource}, true)
                   .proxies("GlyphTransform", {kGlyphTransform})
                   .values("OrientationArray", {"1", "0", "0", "0", "No orientation array"})
                   .pointArray("ScaleArray", "diameter")
                   .value("ScaleFactor", 1)
                   .value("GlyphMode", 0));
  xml += proxy("sources", "PVDReader", kCellReader, kData, Props(kCellReader).value("FileName", folder + "/cell.pvd"));
  xml += proxy("representations", "GeometryRepresentation", kBeadLook, kAll,
               Props(kBeadLook)
                   .proxies("Input", {kSpheres}, true)
                   .value("Representation", "Surface")
                   .pointArray("ColorArrayName", "colour")
                   .value("MapScalars", 0));  // the colour array is the RGB itself
  xml += proxy("representations", "GeometryRepresentation", kCellLook, kAll,
               Props(kCellLook)
                   .proxies("Input", {kCellReader}, true)
                   .value("Representation", "Surface")
                   .pointArray("ColorArrayName", "")
                   .colour("DiffuseColor", look.wallColour)
                   .colour("AmbientColor", look.wallColour)
                   .value("LineWidth", 2));
  xml += proxy("views", "RenderView", kView, kAll,
               Props(kView)
                   .proxies("Representations", {kBeadLook, kCellLook})
                   .vec("ViewSize", {static_cast<double>(look.width), static_cast<double>(look.height)})
                   .value("UseColorPaletteForBackground", 0)
                   .value("BackgroundColorMode", 0)
                   .colour("Background", look.background)
                   .value("OrientationAxesVisibility", 0)
                   .value("CameraParallelProjection", 1)
                   .vec("CameraFocalPoint", {0.5 * L, 0.5 * H, 0.5 * G})
                   .vec("CameraPosition", {0.5 * L, 0.5 * H, 0.5 * G + 4 * std::max(L, H)})
                   .vec("CameraViewUp", {0, 1, 0})
                   .vec("CenterOfRotation", {0.5 * L, 0.5 * H, 0.5 * G})
                   .value("CameraParallelScale", halfHeight));
  xml += proxy("misc", "TimeKeeper", kTimeKeeper, kClient,
               Props(kTimeKeeper)
                   .proxies("Views", {kView})
                   .proxies("TimeSources", {kBeadReader, kContainerFrame, kSpheres, kCellReader}));
  xml += proxy("animation", "TimeAnimationCue", kTimeCue, kClient,
               Props(kTimeCue).proxies("AnimatedProxy", {kTimeKeeper}).value("AnimatedPropertyName", "Time"));
  xml += proxy("animation", "AnimationScene", kAnimation, kClient,
               Props(kAnimation)
                   .proxies("Cues", {kTimeCue})
                   .proxies("TimeKeeper", {kTimeKeeper})
                   .proxies("ViewModules", {kView})
                   .value("PlayMode", 2)  // snap to the data's time steps
                   .value("StartTime", 0)
                   .value("EndTime", lastFrameTime));
  xml += "    <Proxy group=\"misc\" type=\"ViewLayout\" id=\"" + std::to_string(kLayout) + "\" servers=\"" +
         std::to_string(kLayoutServers) + "\">\n      <Layout number_of_elements=\"1\">\n" +
         "        <Item direction=\"0\" fraction=\"0.5\" view=\"" + std::to_string(kView) +
         "\"/>\n      </Layout>\n    </Proxy>\n";
  xml += collection("sources", {{kBeadReader, "beads"},
                                {kContainerFrame, "beads in the container frame"},
                                {kSpheres, "beads as spheres"},
                                {kCellReader, "cell"}});
  xml += collection("pq_helper_proxies." + std::to_string(kSpheres),
                    {{kGlyphTransform, "GlyphTransform"}, {kSphereSource, "Source"}});
  xml += collection("representations", {{kBeadLook, "beads as spheres"}, {kCellLook, "cell"}});
  xml += collection("views", {{kView, "RenderView1"}});
  xml += collection("timekeeper", {{kTimeKeeper, "TimeKeeper1"}});
  xml += collection("animation", {{kAnimation, "AnimationScene1"}, {kTimeCue, "TimeAnimationCue1"}});
  xml += collection("layouts", {{kLayout, "Layout #1"}});
  xml += "  </ServerManagerState>\n</GenericParaViewApplication>\n";
  return xml;
}

}  // namespace saw
