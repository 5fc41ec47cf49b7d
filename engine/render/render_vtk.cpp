// The render module (libblockplan-render.so, engine/module/module.hpp): pictures drawn offscreen
// through PCL's visualizer (VTK).
#include "blockplan/render.hpp"

#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/visualization/pcl_visualizer.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "blockplan/error.hpp"
#include "module.hpp"
#include "render_module.hpp"

namespace blockplan {
namespace {

/// Pale: most of the way to light grey, so that a dimmed part never shares a hue with a shown one.
Rgb dim(Rgb c) {
  auto mix = [](unsigned char x) { return static_cast<unsigned char>(std::lround(0.2 * x + 0.8 * 215)); };
  return {mix(c.r), mix(c.g), mix(c.b)};
}

pcl::PointXYZ point(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

/// The parts of one style class as one mesh with a colour per vertex (one actor, whatever the
/// number of parts).
pcl::PolygonMesh merged_mesh(const Assembly& a, const Picture& picture, const Colours& colours, bool dimmed) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  pcl::PolygonMesh mesh;
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    const PartStyle style = picture.parts.empty() ? PartStyle{} : picture.parts[p];
    if (!style.shown || style.dimmed != dimmed) continue;
    const Rgb c = dimmed ? dim(colours[p]) : colours[p];
    const TriMesh& m = a.parts[p].mesh;
    const auto first = static_cast<std::uint32_t>(cloud.size());
    for (Eigen::Index v = 0; v < m.vertex_count(); ++v) {
      const Eigen::Vector3d x = m.vertices.row(v).transpose() + style.offset;
      pcl::PointXYZRGB q;
      q.x = static_cast<float>(x.x()), q.y = static_cast<float>(x.y()), q.z = static_cast<float>(x.z());
      q.r = c.r, q.g = c.g, q.b = c.b;
      cloud.push_back(q);
    }
    for (Eigen::Index t = 0; t < m.triangle_count(); ++t) {
      pcl::Vertices tri;
      for (int k = 0; k < 3; ++k) tri.vertices.push_back(first + static_cast<std::uint32_t>(m.triangles(t, k)));
      mesh.polygons.push_back(tri);
    }
  }
  pcl::toPCLPointCloud2(cloud, mesh.cloud);
  return mesh;
}

/// A bounding sphere of everything shown, for the camera.
void extent(const Assembly& a, const Picture& picture, Eigen::Vector3d& centre, double& radius) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  auto take = [&](const Eigen::Vector3d& x) { lo = lo.cwiseMin(x), hi = hi.cwiseMax(x); };
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    const PartStyle style = picture.parts.empty() ? PartStyle{} : picture.parts[p];
    if (!style.shown) continue;
    take(a.parts[p].mass.bounds.min() + style.offset);
    take(a.parts[p].mass.bounds.max() + style.offset);
  }
  for (const Arrow& r : picture.arrows) take(r.from), take(r.to);
  for (const Segment& s : picture.lines) take(s.from), take(s.to);
  for (const Marker& m : picture.markers) take(m.at);
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector3d::Zero();
  centre = (lo + hi) / 2;
  radius = std::max(1e-9, (hi - lo).norm() / 2);
}

using pcl::visualization::PCLVisualizer;

/// The shown parts as one mesh, the dimmed ones as another, see-through.
void add_parts(PCLVisualizer& viewer, const Assembly& a, const Picture& picture, const Colours& colours) {
  for (const bool dimmed : {false, true}) {
    const pcl::PolygonMesh mesh = merged_mesh(a, picture, colours, dimmed);
    if (mesh.polygons.empty()) continue;
    const std::string id = dimmed ? "dimmed" : "shown";
    viewer.addPolygonMesh(mesh, id);
    if (dimmed) viewer.setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_OPACITY, 0.35, id);
  }
}

/// An arrow: a thick line to a cone as long as 0.3 of it, at most 0.12 of the picture's radius.
void add_arrow(PCLVisualizer& viewer, const Arrow& r, double radius, int& id) {
  const Eigen::Vector3d along = r.to - r.from;
  const double length = along.norm();
  if (length <= 0) return;
  const double head = std::min(0.3 * length, 0.12 * radius);
  const Eigen::Vector3d neck = r.to - along / length * head;
  const std::string line = "arrow" + std::to_string(id++);
  viewer.addLine(point(r.from), point(neck), r.colour.r / 255.0, r.colour.g / 255.0, r.colour.b / 255.0, line);
  viewer.setShapeRenderingProperties(pcl::visualization::PCL_VISUALIZER_LINE_WIDTH, 4, line);
  pcl::ModelCoefficients cone;
  const Eigen::Vector3d back = -along / length * head;
  cone.values = {static_cast<float>(r.to.x()),
                 static_cast<float>(r.to.y()),
                 static_cast<float>(r.to.z()),
                 static_cast<float>(back.x()),
                 static_cast<float>(back.y()),
                 static_cast<float>(back.z()),
                 20.0f};
  const std::string tip = "arrowhead" + std::to_string(id++);
  viewer.addCone(cone, tip);
  viewer.setShapeRenderingProperties(pcl::visualization::PCL_VISUALIZER_COLOR, r.colour.r / 255.0, r.colour.g / 255.0,
                                     r.colour.b / 255.0, tip);
}

/// The picture's lines and markers.
void add_lines_and_markers(PCLVisualizer& viewer, const Picture& picture, int& id) {
  for (const Segment& s : picture.lines) {
    const std::string line = "line" + std::to_string(id++);
    viewer.addLine(point(s.from), point(s.to), s.colour.r / 255.0, s.colour.g / 255.0, s.colour.b / 255.0, line);
    viewer.setShapeRenderingProperties(pcl::visualization::PCL_VISUALIZER_LINE_WIDTH, 2, line);
  }
  if (picture.markers.empty()) return;
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZRGB>);
  for (const Marker& m : picture.markers) {
    pcl::PointXYZRGB q;
    q.x = static_cast<float>(m.at.x()), q.y = static_cast<float>(m.at.y()), q.z = static_cast<float>(m.at.z());
    q.r = m.colour.r, q.g = m.colour.g, q.b = m.colour.b;
    cloud->push_back(q);
  }
  pcl::visualization::PointCloudColorHandlerRGBField<pcl::PointXYZRGB> colours(cloud);
  viewer.addPointCloud<pcl::PointXYZRGB>(cloud, colours, "markers");
  viewer.setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_POINT_SIZE, picture.marker_size,
                                          "markers");
}

/// Text: the notes at the top left, the legend (the shown parts in their colours, at most 40) down
/// the right-hand side.
void add_text(PCLVisualizer& viewer, const Assembly& a, const Picture& picture, const Colours& colours,
              const RenderOptions& options, int& id) {
  const int font = std::max(10, options.height / 50);
  int y = options.height - font - 8;
  for (const std::string& note : picture.notes) {
    viewer.addText(note, 10, y, font, 0.1, 0.1, 0.1, "note" + std::to_string(id++));
    y -= font + 4;
  }
  if (!picture.legend) return;
  std::vector<std::size_t> shown;
  for (std::size_t p = 0; p < a.parts.size(); ++p)
    if (picture.parts.empty() || picture.parts[p].shown) shown.push_back(p);
  const int small = std::max(9, options.height / 64);
  int ly = options.height - small - 8;
  for (std::size_t k = 0; k < shown.size() && k < 40; ++k) {
    const std::size_t p = shown[k];
    const bool dimmed = !picture.parts.empty() && picture.parts[p].dimmed;
    const Rgb c = dimmed ? dim(colours[p]) : colours[p];
    viewer.addText(a.parts[p].name, options.width - 14 * small, ly, small, c.r / 255.0, c.g / 255.0, c.b / 255.0,
                   "legend" + std::to_string(id++));
    ly -= small + 3;
  }
  if (shown.size() > 40)
    viewer.addText("… " + std::to_string(shown.size() - 40) + " more", options.width - 14 * small, ly, small, 0.3, 0.3,
                   0.3, "legend-more");
}

/// The camera along the picture's view, the bounding sphere fitted into the narrower field of view.
void aim_camera(PCLVisualizer& viewer, const Picture& picture, const RenderOptions& options,
                const Eigen::Vector3d& centre, double radius) {
  const double fov = 30.0 * M_PI / 180.0;
  const double aspect = static_cast<double>(options.width) / options.height;
  const double half = std::min(fov / 2, std::atan(std::tan(fov / 2) * aspect));
  const double distance = radius / std::sin(half) * 1.08;
  const Eigen::Vector3d eye = centre + picture.view.normalized() * distance;
  viewer.setCameraPosition(eye.x(), eye.y(), eye.z(), centre.x(), centre.y(), centre.z(), picture.up.x(),
                           picture.up.y(), picture.up.z());
  viewer.setCameraFieldOfView(fov);
  viewer.setCameraClipDistances(std::max(1e-6, distance - 2 * radius), distance + 2 * radius);
}

/// The picture drawn by VTK into `png`, which render_picture checked can be written.
void draw(const Assembly& a, const Picture& picture, const Colours& colours, const std::filesystem::path& png,
          const RenderOptions& options) {
  PCLVisualizer viewer("blockplan", true);
  viewer.getRenderWindow()->SetOffScreenRendering(1);
  viewer.setSize(options.width, options.height);
  viewer.setBackgroundColor(kBackground.r / 255.0, kBackground.g / 255.0, kBackground.b / 255.0);
  viewer.setShowFPS(false);
  add_parts(viewer, a, picture, colours);
  Eigen::Vector3d centre;
  double radius;
  extent(a, picture, centre, radius);
  int id = 0;
  for (const Arrow& r : picture.arrows) add_arrow(viewer, r, radius, id);
  add_lines_and_markers(viewer, picture, id);
  add_text(viewer, a, picture, colours, options, id);
  aim_camera(viewer, picture, options, centre, radius);
  viewer.spinOnce(1, true);
  viewer.saveScreenshot(png.string());
}

const detail::RenderModule table{
    [](const Assembly& a, const Picture& picture, const Colours& colours, const std::filesystem::path& png,
       const RenderOptions& options) { return detail::guarded([&] { draw(a, picture, colours, png, options); }); }};

}  // namespace

}  // namespace blockplan

BLOCKPLAN_MODULE(render, blockplan::table)
