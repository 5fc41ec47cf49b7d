// Pictures as a user makes them, with no display set (blockplan starts Xvfb itself): every file a
// valid PNG of the requested size, parts drawn where they are, the moving set's colour in each step
// picture, the removal cone's shells red where another part fills them.
#include <doctest/doctest.h>
#include <png.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "blockplan/assembly.hpp"
#include "blockplan/render.hpp"
#include "blockplan/report.hpp"
#include "support.hpp"

namespace render_tests {  // the stages' tests share executables (tests/meson.build)

using namespace blockplan;
namespace fs = std::filesystem;

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;
};

/// Decodes a PNG with libpng into 8-bit RGB; fails the test when the file is not a valid PNG.
Image read_png(const fs::path& file) {
  Image image;
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  REQUIRE_MESSAGE(png_image_begin_read_from_file(&png, file.string().c_str()) != 0, file.string() << " is not a PNG");
  png.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> buffer(PNG_IMAGE_SIZE(png));
  REQUIRE(png_image_finish_read(&png, nullptr, buffer.data(), 0, nullptr) != 0);
  image.width = static_cast<int>(png.width), image.height = static_cast<int>(png.height);
  for (std::size_t k = 0; k + 2 < buffer.size(); k += 3)
    image.pixels.push_back({buffer[k], buffer[k + 1], buffer[k + 2]});
  return image;
}

double hue_of(const Rgb& c, double& saturation) {
  const double r = c.r / 255.0, g = c.g / 255.0, b = c.b / 255.0;
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b}), d = hi - lo;
  saturation = hi > 0 ? d / hi : 0;
  if (d <= 0) return 0;
  double h = hi == r ? std::fmod((g - b) / d, 6.0) : hi == g ? (b - r) / d + 2 : (r - g) / d + 4;
  return std::fmod(h * 60 + 360, 360);
}

/// Pixels of about the hue of `colour` (shading changes brightness, not hue), well saturated.
std::size_t pixels_like(const Image& image, const Rgb& colour) {
  double s0 = 0;
  const double h0 = hue_of(colour, s0);
  std::size_t count = 0;
  for (const Rgb& p : image.pixels) {
    double s = 0;
    const double h = hue_of(p, s);
    const double dh = std::min(std::abs(h - h0), 360 - std::abs(h - h0));
    if (s > 0.4 && dh < 6) ++count;
  }
  return count;
}

std::size_t not_background(const Image& image) {
  std::size_t count = 0;
  for (const Rgb& p : image.pixels) count += p == kBackground ? 0 : 1;
  return count;
}

}  // namespace

TEST_CASE("render draws the module box's plan: every picture at the requested size, parts and moving sets visible") {
  unsetenv("DISPLAY");  // as in CI: blockplan must start its own display
  const fs::path assembly = fs::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "module_box";
  const auto dir = test::scratch("render_module_box");
  const fs::path plan = dir / "plan.json";
  REQUIRE(
      test::run_cli("plan " + assembly.string() + " --lookahead -q --out " + plan.string(), "render_plan").exit_code ==
      0);
  const auto r = test::run_cli("render " + assembly.string() + " " + plan.string() + " --out " +
                                   (dir / "pictures").string() + " --size 640x480 --progress always",
                               "render");
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("pictures") != std::string::npos);
  // progress counts the pictures: the assembly, 11 steps, exploded; then the tree and the heatmap
  CHECK(r.err.find("blockplan render: pictures 13/13 pictures") != std::string::npos);
  CHECK(r.err.find("blockplan render: DIG heatmap") != std::string::npos);
  CHECK(r.err.find("blockplan render: done in ") != std::string::npos);

  const Assembly a = load_assembly(assembly);
  const std::vector<PlanStep> steps = read_plan_steps(plan);
  REQUIRE(steps.size() == 11);
  std::vector<std::string> names{"assembly.png", "exploded.png", "tree.png", "dig.png"};
  for (std::size_t k = 1; k <= steps.size(); ++k)
    names.push_back((k < 10 ? "step-0" : "step-") + std::to_string(k) + ".png");
  for (const std::string& name : names) {
    CAPTURE(name);
    const Image image = read_png(dir / "pictures" / name);
    CHECK(image.width == 640);
    CHECK(image.height == 480);
    // something is drawn: parts, nodes or cells cover a real share of the picture
    CHECK(not_background(image) > image.pixels.size() / 50);
  }
  // the whole assembly shows the case (the base, largest) in its colour
  CHECK(pixels_like(read_png(dir / "pictures" / "assembly.png"),
                    part_rgb(static_cast<std::size_t>(a.find_part("case")))) > 1000);
  // each step shows its moving set in its own colour
  for (std::size_t k = 0; k < steps.size(); ++k) {
    CAPTURE(k);
    const Image image = read_png(dir / "pictures" / names[4 + k]);
    std::size_t seen = 0;
    for (const std::string& part : steps[k].moving)
      seen += pixels_like(image, part_rgb(static_cast<std::size_t>(a.find_part(part))));
    CHECK(seen > 100);
  }
}

TEST_CASE("render-cone: the cube in the notch has a quarter-sphere cone; the slab fills part of the shells") {
  unsetenv("DISPLAY");
  const auto dir = test::scratch("render_cone");
  const fs::path fixtures = fs::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "fixtures";
  auto r = test::run_cli("render-cone " + (fixtures / "cube_notch").string() + " --part cube --size 500x400 --out " +
                             (dir / "cube.png").string(),
                         "render_cone");
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("cone (3 DOF, 1.570 sr)") != std::string::npos);  // π/2 steradians
  const Image cube = read_png(dir / "cube.png");
  CHECK(cube.width == 500);
  CHECK(cube.height == 400);
  CHECK(pixels_like(cube, Rgb{30, 110, 220}) > 200);  // free shell points

  r = test::run_cli(
      "render-cone " + (fixtures / "slab_over_part").string() + " --part cube --out " + (dir / "slab.png").string(),
      "render_cone");
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("inside other parts (red)") != std::string::npos);
  CHECK(pixels_like(read_png(dir / "slab.png"), Rgb{220, 30, 30}) > 50);  // blocked shell points

  // --quiet: the picture and nothing said
  fs::remove(dir / "slab.png");
  r = test::run_cli(
      "render-cone " + (fixtures / "slab_over_part").string() + " --part cube -q --out " + (dir / "slab.png").string(),
      "render_cone");
  CHECK(r.exit_code == 0);
  CHECK(r.out.empty());
  CHECK(r.err.empty());
  CHECK(fs::exists(dir / "slab.png"));
}

TEST_CASE("render refuses a bad size and a plan of another assembly") {
  unsetenv("DISPLAY");
  const fs::path fixtures = fs::path(BLOCKPLAN_SOURCE_ROOT) / "data" / "fixtures";
  const auto dir = test::scratch("render_bad");
  auto r = test::run_cli(
      "render-cone " + (fixtures / "cube_notch").string() + " --part cube --size 12 --out " + (dir / "x.png").string(),
      "render_bad");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--size must be WIDTHxHEIGHT") != std::string::npos);
  r = test::run_cli(
      "render-cone " + (fixtures / "cube_notch").string() + " --part nothing --out " + (dir / "x.png").string(),
      "render_bad");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("no part named 'nothing'") != std::string::npos);
  const fs::path plan = dir / "plan.json";
  REQUIRE(test::run_cli("plan " + (fixtures / "cube_notch").string() + " -q --out " + plan.string(), "render_bad")
              .exit_code == 0);
  r = test::run_cli("render " + (fixtures / "table").string() + " " + plan.string() + " --out " + (dir / "p").string(),
                    "render_bad");
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("not 'table'") != std::string::npos);
}

}  // namespace render_tests
