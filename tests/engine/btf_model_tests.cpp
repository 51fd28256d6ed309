#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numbers>

#include "compress/colour_space.h"
#include "compress/polygon_compressor.h"
#include "format/colour_terms.h"
#include "format/btf_database.h"
#include "format/crc32.h"
#include "format/model_file.h"
#include "engine/render/btf_view.h"
#include "engine/render/database_source.h"
#include "engine/render/deformation.h"
#include "image/image_diff.h"
#include "engine/vk/render_target.h"
#include "support/gpu_fixture.h"
#include "support/test_data.h"

using namespace btfx;

namespace {

glm::dvec3 direction(double azimuthDeg, double elevationDeg) {
  const double a = azimuthDeg * std::numbers::pi / 180, e = elevationDeg * std::numbers::pi / 180;
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

const glm::dvec3 kCorners[3] = {{-0.5, -0.4, 0}, {0.5, -0.4, 0}, {0, 0.5, 0}}; // facing +z

// One triangle whose textures are known in closed form: red = 40 + 20 v + 2 l (the condition only),
// green = 100 + 50 s0 (a texel gradient along corner 0 to corner 1), blue = 128. Lattice: views 4 x 2
// (90 degrees apart, elevations 0 and 30), lights 4 x 3 (elevations -30, 0, 30), 6 texels (side 3; or
// another side n, n (n + 1) / 2 texels).
format::PolygonTextures knownTextures(size_t n = 3) {
  format::PolygonTextures p;
  p.grid = {n * (n + 1) / 2, 4, 2, 4, 3};
  p.channels = 3;
  const size_t T = p.grid.textures(), texels = p.grid.texels;
  p.values.resize(3 * T * p.grid.texels);
  p.present.assign(T, 1);
  for (size_t v = 0; v < p.grid.views(); ++v)
    for (size_t l = 0; l < p.grid.lights(); ++l)
      for (size_t r = 0, i = 0; r < n; ++r)
        for (size_t c = 0; c + r < n; ++c, ++i) {
          const size_t tex = v * p.grid.lights() + l;
          p.values[(0 * T + tex) * texels + i] = float(40 + 20 * v + 2 * l);
          p.values[(1 * T + tex) * texels + i] = float(100.0 + 50.0 * double(c) / double(n - 1));
          p.values[(2 * T + tex) * texels + i] = 128.0f;
        }
  return p;
}

format::Mesh knownMesh() {
  format::Mesh mesh;
  for (const glm::dvec3& c : kCorners) mesh.positions.insert(mesh.positions.end(), {float(c.x), float(c.y), float(c.z)});
  mesh.indices = {0, 1, 2};
  return mesh;
}

format::Model knownModel(format::Method method = format::Method::Tpe3, size_t side = 3) {
  const format::PolygonTextures p = knownTextures(side);
  compress::ChannelOptions options = compress::paperChannelOptions(method);
  options.rule.rssPerTexture = 0.01; // near exact: this test checks rendering, not compression
  format::Model m;
  m.grid = p.grid;
  m.channels = 3;
  m.stepDegrees[0] = 90, m.stepDegrees[1] = 30, m.stepDegrees[2] = 90, m.stepDegrees[3] = 30;
  m.tensors = compress::compressPolygon(p, options, "test");
  m.mesh = knownMesh();
  return m;
}

engine::BtfView viewFrom(double cameraAzimuth, double turntable, double lightAzimuth) {
  engine::BtfView v;
  v.camera = engine::lookAtCamera(3.0 * direction(cameraAzimuth, 0), {0, 0, 0}, {0, 1, 0}, 35.0, 160, 120);
  v.turntableDegrees = turntable;
  v.lightDirection = direction(lightAzimuth, 0);
  v.viewElevationStart = 0;
  v.lightElevationStart = -30;
  return v;
}

// The 8-bit code of channel ch at the pixel where object point p (at turntable angle) lands.
double codeAt(const image::ImageData& image, const engine::BtfView& v, glm::dvec3 p, int ch) {
  const double a = v.turntableDegrees * std::numbers::pi / 180;
  const glm::dvec3 world(std::cos(a) * p.x + std::sin(a) * p.z, p.y, -std::sin(a) * p.x + std::cos(a) * p.z);
  const glm::dvec2 px = v.camera.project(world);
  return 255.0 * image::linearToSrgb(image.pixel(int(std::lround(px.x)), int(std::lround(px.y)))[ch]);
}

glm::dvec3 blend(double b0, double b1, double b2) { return b0 * kCorners[0] + b1 * kCorners[1] + b2 * kCorners[2]; }

} // namespace

TEST_CASE("a compressed model renders the textures its conditions select") {
  test::GpuFixture gpu;
  const format::Model model = knownModel();
  const glm::dvec3 centroid = blend(1.0 / 3, 1.0 / 3, 1.0 / 3);

  SUBCASE("on a lattice point: one texture (view 0, light 4)") {
    const engine::BtfView v = viewFrom(0, 0, 90);
    const image::ImageData image = engine::renderBtfModel(gpu.device(), model, v);
    CHECK(codeAt(image, v, centroid, 0) == doctest::Approx(48).epsilon(0.02));
    CHECK(codeAt(image, v, centroid, 2) == doctest::Approx(128).epsilon(0.02));
  }
  SUBCASE("halfway between two view samples: their mean (views 0 and 2)") {
    const engine::BtfView v = viewFrom(45, 0, 90);
    const image::ImageData image = engine::renderBtfModel(gpu.device(), model, v);
    CHECK(codeAt(image, v, centroid, 0) == doctest::Approx(68).epsilon(0.02));
  }
  SUBCASE("the turntable turns the object frame: 90 degrees on, the same texture as the first case") {
    const engine::BtfView v = viewFrom(90, 90, 180);
    const image::ImageData image = engine::renderBtfModel(gpu.device(), model, v);
    CHECK(codeAt(image, v, centroid, 0) == doctest::Approx(48).epsilon(0.02));
  }
  SUBCASE("texels interpolate across the triangle's lattice") {
    const engine::BtfView v = viewFrom(0, 0, 90);
    const image::ImageData image = engine::renderBtfModel(gpu.device(), model, v);
    // green = 100 + 50 s0, s0 the weight of corner 1.
    CHECK(codeAt(image, v, centroid, 1) == doctest::Approx(100 + 50.0 / 3).epsilon(0.02));
    CHECK(codeAt(image, v, blend(0.1, 0.8, 0.1), 1) == doctest::Approx(140).epsilon(0.02));
    CHECK(codeAt(image, v, blend(0.8, 0.1, 0.1), 1) == doctest::Approx(105).epsilon(0.02));
    // Off the triangle: the background.
    CHECK(codeAt(image, v, {0.9, 0.5, 0}, 0) < 2.0);
  }
}

TEST_CASE("a still frame reuses the last plan and cache; a moved light is planned and decoded anew") {
  test::GpuFixture gpu;
  const format::Model model = knownModel();
  engine::ModelTextureSource source(gpu.device(), model);
  engine::BtfModelPass pass(gpu.device(), source, engine::RenderPath::Decode, engine::cacheSlotsFor(source, false));
  engine::BtfView v = viewFrom(45, 0, 90); // between two view samples: several textures
  const glm::dvec3 centroid = blend(1.0 / 3, 1.0 / 3, 1.0 / 3);
  auto frame = [&](engine::FrameStats& stats) {
    const engine::ViewFrame f(source, v);
    engine::RenderTarget target(gpu.device(), uint32_t(v.camera.width), uint32_t(v.camera.height));
    engine::FrameContext frames(gpu.device(), 1);
    engine::Frame& fr = frames.begin();
    stats = pass.prepare(fr, f.conditions);
    target.begin(fr.cmd(), v.background);
    pass.draw(fr, f.objectToClip);
    target.end(fr.cmd());
    frames.submit();
    frames.wait();
    return target.readback();
  };
  engine::FrameStats first, still, moved;
  const image::ImageData a = frame(first);
  const image::ImageData b = frame(still);
  CHECK(first.texturesDecoded > 0);
  CHECK(still.texturesDecoded == 0);
  CHECK(still.texturesUsed == first.texturesUsed);
  CHECK(codeAt(b, v, centroid, 0) == codeAt(a, v, centroid, 0));
  CHECK(codeAt(b, v, centroid, 0) == doctest::Approx(68).epsilon(0.02));
  v.lightDirection = direction(0, 0); // light sample 1 instead of 4: red 40 + 20 v + 2 l drops by 6
  const image::ImageData c = frame(moved);
  CHECK(moved.texturesDecoded > 0);
  CHECK(codeAt(c, v, centroid, 0) == doctest::Approx(62).epsilon(0.02));
}

TEST_CASE("deforming by a rigid turn looks the same as turning the turntable") {
  // A deformation that turns the whole mesh by 90 degrees about +y moves the geometry and, through R_d,
  // the lookup directions: the same picture as the object turned 90 degrees on the turntable.
  test::GpuFixture gpu;
  const format::Model model = knownModel();
  engine::BtfView turned = viewFrom(90, 90, 180);
  engine::BtfView deformed = viewFrom(90, 0, 180);
  for (size_t i = 0; i < model.mesh.positions.size(); i += 3)
    deformed.deformedPositions.insert(deformed.deformedPositions.end(),
                                      {model.mesh.positions[i + 2], model.mesh.positions[i + 1], -model.mesh.positions[i]});
  const image::ImageData a = engine::renderBtfModel(gpu.device(), model, turned);
  const image::ImageData b = engine::renderBtfModel(gpu.device(), model, deformed);
  const image::DiffReport r = image::compareImages(b, a, {2, 0.002});
  MESSAGE("deformed vs turned: PSNR " << r.psnr << " dB, largest difference " << r.maxDifference);
  CHECK(r.passed);
  CHECK(codeAt(b, turned, blend(1.0 / 3, 1.0 / 3, 1.0 / 3), 0) == doctest::Approx(48).epsilon(0.02));
}

TEST_CASE("a model that mixes methods tensor by tensor draws what a single-method model draws") {
  // Red by SVD, green by 4D TPE, blue by Tucker, against the all-3D-TPE model: every one near exact.
  test::GpuFixture gpu;
  format::Model mixed = knownModel(format::Method::Svd);
  mixed.tensors[1] = knownModel(format::Method::Tpe4).tensors[1];
  mixed.tensors[2] = knownModel(format::Method::Tucker).tensors[2];
  REQUIRE(mixed.tensors[2].method == format::Method::Tucker);
  const format::Model single = knownModel(format::Method::Tpe3);
  for (engine::BtfView v : {viewFrom(0, 0, 90), viewFrom(37, 20, 130)})
    for (const engine::RenderPath path : {engine::RenderPath::Decode, engine::RenderPath::Factored}) {
      v.path = path;
      const image::DiffReport r =
          image::compareImages(engine::renderBtfModel(gpu.device(), mixed, v), engine::renderBtfModel(gpu.device(), single, v), {1, 0.0});
      MESSAGE(std::string(engine::renderPathName(path)) << ": mixed vs single: PSNR " << r.psnr << " dB, largest difference " << r.maxDifference);
      CHECK(r.passed);
    }
}

TEST_CASE("the factored path draws the decode path's picture, for every method") {
  // Both paths compute the same linear function of the stored numbers in a different order, so they
  // agree to float round-off: within 1 code (8-bit sRGB) everywhere.
  test::GpuFixture gpu;
  for (const format::Method method :
       {format::Method::Svd, format::Method::Tpe3, format::Method::Tpe4, format::Method::Tucker, format::Method::Colour}) {
    const std::string name(format::methodName(method));
    CAPTURE(name);
    const format::Model model = knownModel(method);
    for (engine::BtfView v : {viewFrom(0, 0, 90), viewFrom(37, 20, 130), viewFrom(-30, 10, 300)}) {
      for (const bool deformed : {false, true}) {
        if (deformed) v.deformedPositions = engine::twistPositions(model.mesh.positions, 60.0);
        v.path = engine::RenderPath::Decode;
        const image::ImageData a = engine::renderBtfModel(gpu.device(), model, v);
        v.path = engine::RenderPath::Factored;
        const image::ImageData b = engine::renderBtfModel(gpu.device(), model, v);
        const image::DiffReport r = image::compareImages(b, a, {1, 0.0});
        MESSAGE("factored vs decode: PSNR " << r.psnr << " dB, largest difference " << r.maxDifference);
        CHECK(r.passed);
        // The triangle covers part of the frame: the comparison is not of two empty images.
        CHECK(codeAt(a, v, blend(1.0 / 3, 1.0 / 3, 1.0 / 3), 2) > 100);
      }
    }
  }
}

TEST_CASE("a raw database renders through the same pass as its compressed model, and its missing textures drop out") {
  test::GpuFixture gpu;
  const std::filesystem::path dir = std::filesystem::path(BTFX_TEST_OUTPUT_DIR) / "btf_model";
  std::filesystem::create_directories(dir);
  auto writeDatabase = [&](const std::filesystem::path& path, const format::PolygonTextures& p) {
    format::DatabaseInfo info;
    info.grid = p.grid;
    info.channels = 3;
    info.format = format::SampleFormat::U8;
    const float steps[4] = {90, 30, 90, 30};
    std::copy(steps, steps + 4, info.stepDegrees);
    info.mesh = knownMesh();
    format::DatabaseWriter writer(path, info);
    writer.write(p);
    writer.commit();
  };
  format::PolygonTextures p = knownTextures();
  writeDatabase(dir / "known.btfdb", p);
  const format::Model model = knownModel();

  const engine::BtfView between = viewFrom(45, 0, 90); // halfway between views 0 and 2, light 4
  engine::DatabaseTextureSource database(dir / "known.btfdb");
  const image::ImageData raw = engine::renderView(gpu.device(), database, between);
  const image::ImageData compressed = engine::renderBtfModel(gpu.device(), model, between);
  const image::DiffReport r = image::compareImages(compressed, raw, {1, 0.0});
  MESSAGE("compressed model vs raw database: PSNR " << r.psnr << " dB, largest difference " << r.maxDifference);
  CHECK(r.passed);
  CHECK(codeAt(raw, between, blend(1.0 / 3, 1.0 / 3, 1.0 / 3), 0) == doctest::Approx(68).epsilon(0.02));
  CHECK(database.recordsRead() >= 1);

  // View 2 (azimuth 90, elevation 0) under light 4 missing: the blend renormalises onto view 0 (red 48).
  const size_t view2 = 1 * p.grid.viewPhi + 0, light4 = 4; // i_vtheta 1, i_vphi 0
  const size_t missing = view2 * p.grid.lights() + light4;
  p.present[missing] = 0;
  for (size_t c = 0; c < 3; ++c)
    for (size_t t = 0; t < p.grid.texels; ++t) p.values[(c * p.grid.textures() + missing) * p.grid.texels + t] = 0;
  writeDatabase(dir / "known_missing.btfdb", p);
  engine::DatabaseTextureSource holes(dir / "known_missing.btfdb");
  const image::ImageData renormalised = engine::renderView(gpu.device(), holes, between);
  CHECK(codeAt(renormalised, between, blend(1.0 / 3, 1.0 / 3, 1.0 / 3), 0) == doctest::Approx(48).epsilon(0.02));
  CHECK(codeAt(renormalised, between, blend(1.0 / 3, 1.0 / 3, 1.0 / 3), 2) == doctest::Approx(128).epsilon(0.02));

  // The same database as version 2 (whole records, no part checksums): the source reads whole records and
  // draws the same picture, where version 3 reads only the presence flags and the textures it draws.
  {
    std::ifstream in(dir / "known.btfdb", std::ios::binary);
    std::vector<char> v3((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    format::DatabaseReader reader = format::DatabaseReader::open(dir / "known.btfdb").take();
    const size_t records = 128 + 12 * reader.info().mesh.vertexCount() + 12 * reader.info().polygonCount();
    const size_t record3 = format::recordSize(reader.info(), 3), record2 = format::recordSize(reader.info(), 2);
    std::vector<char> v2(v3.begin(), v3.begin() + ptrdiff_t(records));
    const uint32_t version = 2;
    std::memcpy(v2.data() + 8, &version, 4);
    const auto* head = reinterpret_cast<const std::byte*>(v2.data());
    const uint32_t headerCrc = format::crc32(std::span(head + 128, records - 128), format::crc32(std::span(head, 124)));
    std::memcpy(v2.data() + 124, &headerCrc, 4);
    for (size_t q = 0; q < reader.info().polygonCount(); ++q) {
      const size_t at = v2.size();
      v2.insert(v2.end(), v3.begin() + ptrdiff_t(records + q * record3), v3.begin() + ptrdiff_t(records + q * record3 + record2 - 4));
      const uint32_t crc = format::crc32(std::as_bytes(std::span(v2.data() + at, record2 - 4)));
      v2.resize(v2.size() + 4);
      std::memcpy(v2.data() + v2.size() - 4, &crc, 4);
    }
    std::ofstream(dir / "known_v2.btfdb", std::ios::binary).write(v2.data(), std::streamsize(v2.size()));
    engine::DatabaseTextureSource old(dir / "known_v2.btfdb");
    const image::ImageData oldRaw = engine::renderView(gpu.device(), old, between);
    CHECK(image::compareImages(oldRaw, raw, {0, 0.0}).maxDifference == 0);
    CHECK(database.bytesRead() < old.bytesRead());
  }

  // A raw database has no factors: the factored path refuses it.
  engine::BtfView factored = between;
  factored.path = engine::RenderPath::Factored;
  CHECK_THROWS_AS(engine::renderView(gpu.device(), database, factored), Failure);
}

TEST_CASE("alpha: background captured at the contour never bleeds in (paper 5.2)") {
  // Views at azimuth 0 (i_vtheta 0) see the object: alpha 1. Views at azimuth 90 (i_vtheta 1) saw only
  // background there: alpha 0 and a planted magenta. Halfway between them, without alpha the magenta
  // is half the colour; with alpha it drops out and the polygon covers half the pixel.
  test::GpuFixture gpu;
  format::PolygonTextures p = knownTextures();
  const format::Grid& g = p.grid;
  p.alpha.assign(g.textures() * g.texels, 1.0f);
  for (size_t vphi = 0; vphi < g.viewPhi; ++vphi)
    for (size_t l = 0; l < g.lights(); ++l) {
      const size_t texture = (1 * g.viewPhi + vphi) * g.lights() + l;
      for (size_t t = 0; t < g.texels; ++t) {
        p.alpha[texture * g.texels + t] = 0.0f;
        p.values[(0 * g.textures() + texture) * g.texels + t] = 250.0f;
        p.values[(1 * g.textures() + texture) * g.texels + t] = 0.0f;
        p.values[(2 * g.textures() + texture) * g.texels + t] = 250.0f;
      }
    }
  compress::ChannelOptions options = compress::paperChannelOptions(format::Method::Tpe3);
  options.rule.rssPerTexture = 0.01;
  format::Model model;
  model.grid = g;
  model.channels = 3;
  model.stepDegrees[0] = 90, model.stepDegrees[1] = 30, model.stepDegrees[2] = 90, model.stepDegrees[3] = 30;
  model.viewElevationStartDeg = 0, model.lightElevationStartDeg = -30;
  model.tensors = compress::compressPolygon(p, options, "test");
  model.alpha.push_back(compress::compressAlpha(p, options, false, "test"));
  model.mesh = knownMesh();
  REQUIRE(model.alphaChannel(0) != nullptr);

  engine::BtfView v = viewFrom(45, 0, 90);
  v.background = {0, 0, 0, 1};
  const glm::dvec3 centroid = blend(1.0 / 3, 1.0 / 3, 1.0 / 3);
  v.alpha = false;
  const image::ImageData off = engine::renderBtfModel(gpu.device(), model, v);
  CHECK(codeAt(off, v, centroid, 0) == doctest::Approx((48 + 250) / 2.0).epsilon(0.02));
  CHECK(codeAt(off, v, centroid, 2) == doctest::Approx((128 + 250) / 2.0).epsilon(0.02));
  v.alpha = true;
  const image::ImageData on = engine::renderBtfModel(gpu.device(), model, v);
  // Half coverage over a black frame: linear colour halves; decoded it is the clean colour's.
  auto linearAt = [&](const image::ImageData& image, int ch) {
    const glm::dvec2 px = v.camera.project(centroid);
    return double(image.pixel(int(std::lround(px.x)), int(std::lround(px.y)))[ch]);
  };
  CHECK(linearAt(on, 0) == doctest::Approx(0.5 * image::srgbToLinear(48.0 / 255)).epsilon(0.03));
  CHECK(linearAt(on, 2) == doctest::Approx(0.5 * image::srgbToLinear(128.0 / 255)).epsilon(0.03));
  CHECK(linearAt(on, 1) == doctest::Approx(0.5 * image::srgbToLinear((100.0 + 50.0 / 3) / 255)).epsilon(0.03));
  // At a view that saw the object, alpha changes nothing.
  engine::BtfView front = viewFrom(0, 0, 90);
  const image::ImageData a = engine::renderBtfModel(gpu.device(), model, front);
  front.alpha = false;
  const image::ImageData b = engine::renderBtfModel(gpu.device(), model, front);
  CHECK(image::compareImages(a, b, {1, 0.0}).passed);
  CHECK(codeAt(a, front, centroid, 0) == doctest::Approx(48).epsilon(0.02));
}

TEST_CASE("a lum/chroma model draws the RGB model's picture, on the decode and the factored path") {
  test::GpuFixture gpu;
  const format::Model rgb = knownModel();
  format::PolygonTextures p = knownTextures();
  compress::rgbToLumChroma(p.values, p.grid.textures() * p.grid.texels);
  compress::ChannelOptions options = compress::paperChannelOptions(format::Method::Tpe3);
  options.rule.rssPerTexture = 0.01;
  format::Model ycc = rgb;
  ycc.tensors = compress::compressPolygon(p, options, "test");
  ycc.colourSpace = format::ColourSpace::LumChroma;
  for (const engine::RenderPath path : {engine::RenderPath::Decode, engine::RenderPath::Factored}) {
    CAPTURE(engine::renderPathName(path));
    engine::BtfView v = viewFrom(45, 0, 90);
    v.path = path;
    const image::ImageData a = engine::renderBtfModel(gpu.device(), rgb, v);
    const image::ImageData b = engine::renderBtfModel(gpu.device(), ycc, v);
    for (const glm::dvec3& at : {blend(1.0 / 3, 1.0 / 3, 1.0 / 3), blend(0.1, 0.8, 0.1), blend(0.8, 0.1, 0.1)})
      for (int ch = 0; ch < 3; ++ch) CHECK(std::abs(codeAt(b, v, at, ch) - codeAt(a, v, at, ch)) < 0.6);
    CHECK(codeAt(b, v, blend(1.0 / 3, 1.0 / 3, 1.0 / 3), 0) == doctest::Approx(68).epsilon(0.02));
  }
}

TEST_CASE("a colour-mode model draws the per-channel model's picture, on the decode and the factored path") {
  test::GpuFixture gpu;
  const format::Model channels = knownModel();
  const format::Model colour = knownModel(format::Method::Colour);
  REQUIRE(format::colourMode(colour, 0));
  REQUIRE(colour.tensors[0].terms.terms() > 0);
  for (const engine::RenderPath path : {engine::RenderPath::Decode, engine::RenderPath::Factored}) {
    CAPTURE(engine::renderPathName(path));
    for (engine::BtfView v : {viewFrom(45, 0, 90), viewFrom(-30, 10, 300)}) {
      v.path = path;
      const image::ImageData a = engine::renderBtfModel(gpu.device(), channels, v);
      const image::ImageData b = engine::renderBtfModel(gpu.device(), colour, v);
      for (const glm::dvec3& at : {blend(1.0 / 3, 1.0 / 3, 1.0 / 3), blend(0.1, 0.8, 0.1), blend(0.8, 0.1, 0.1)})
        for (int ch = 0; ch < 3; ++ch) CHECK(std::abs(codeAt(b, v, at, ch) - codeAt(a, v, at, ch)) < 0.6);
    }
    engine::BtfView v = viewFrom(45, 0, 90);
    v.path = path;
    const image::ImageData b = engine::renderBtfModel(gpu.device(), colour, v);
    CHECK(codeAt(b, v, blend(1.0 / 3, 1.0 / 3, 1.0 / 3), 0) == doctest::Approx(68).epsilon(0.02)); // red, as the lum/chroma test reads it
    CHECK(codeAt(b, v, blend(1.0 / 3, 1.0 / 3, 1.0 / 3), 2) > 100);                                  // blue 128: sRGB of it
  }
}

TEST_CASE("frames in flight draw what frames drawn one at a time draw, on both paths") {
  test::GpuFixture gpu;
  const format::Model model = knownModel();
  engine::ModelTextureSource source(gpu.device(), model);
  const std::vector<engine::BtfView> views = {viewFrom(0, 0, 90), viewFrom(45, 0, 90), viewFrom(45, 0, 90),
                                              viewFrom(20, 30, 10), viewFrom(-30, 0, 135), viewFrom(0, 0, 90)};
  for (const engine::RenderPath path : {engine::RenderPath::Decode, engine::RenderPath::Factored}) {
    CAPTURE(engine::renderPathName(path));
    std::vector<image::ImageData> alone;
    for (engine::BtfView v : views) {
      v.path = path;
      alone.push_back(engine::renderView(gpu.device(), source, v));
    }
    // One pass and one target, two frames in flight, nothing waited for until the end; a cache small
    // enough that later frames evict what earlier ones decoded.
    engine::BtfModelPass pass(gpu.device(), source, path, 9); // nine: each frame evicts the last one's textures
    engine::RenderTarget target(gpu.device(), uint32_t(views[0].camera.width), uint32_t(views[0].camera.height));
    engine::FrameContext frames(gpu.device(), 2);
    std::vector<engine::Readback> inFlight;
    for (const engine::BtfView& v : views) {
      const engine::ViewFrame vf(source, v);
      engine::Frame& f = frames.begin();
      pass.prepare(f, vf.conditions);
      target.begin(f.cmd(), v.background);
      pass.draw(f, vf.objectToClip, v.alpha);
      target.end(f.cmd());
      inFlight.push_back(target.recordReadback(f));
      frames.submit();
    }
    frames.wait();
    for (size_t i = 0; i < views.size(); ++i) {
      CAPTURE(i);
      CHECK(inFlight[i].image().rgba == alone[i].rgba); // the same bytes
    }
  }
}

TEST_CASE("a frame keeps what it uses and its upload ring until the GPU has finished it") {
  test::GpuFixture gpu;
  engine::FrameContext frames(gpu.device(), 2);
  auto kept = std::make_shared<int>(7);
  const std::weak_ptr<int> watch = kept;
  engine::Frame& first = frames.begin();
  first.keep(std::move(kept));
  const uint32_t data[4] = {1, 2, 3, 4};
  const engine::BufferRange a = first.upload(data, sizeof(data));
  const engine::BufferRange b = first.upload(data, sizeof(data));
  CHECK(a.offset % 16 == 0);
  CHECK(b.offset % 16 == 0);
  CHECK((a.buffer != b.buffer || b.offset >= a.offset + a.size)); // ranges of one frame never overlap
  frames.submit();
  CHECK_FALSE(watch.expired()); // submitted, not waited for
  frames.begin(); // the other slot: frame 0 may still run
  CHECK_FALSE(watch.expired());
  frames.submit();
  engine::Frame& third = frames.begin(); // frame 0's slot again: it is waited for and retired
  CHECK(watch.expired());
  CHECK(third.index() == 2);
  const engine::BufferRange again = third.upload(data, sizeof(data));
  CHECK(again.buffer == a.buffer); // the retired frame's ring is reused from its start
  CHECK(again.offset == a.offset);
  frames.submit();
  frames.wait();
}

TEST_CASE("a model file is read polygon by polygon as frames draw them, in place, and draws the model's picture") {
  // Two polygons back to back: A (3D TPE, 16-bit: read where it lies in the file) faces +z, B (Tucker: decoded)
  // faces -z, half a unit behind. 28 texels a texture (side 7): rows as the shaders step them.
  test::GpuFixture gpu;
  format::Model model = knownModel(format::Method::Tpe3, 7);
  const format::Model tucker = knownModel(format::Method::Tucker, 7);
  model.tensors.insert(model.tensors.end(), tucker.tensors.begin(), tucker.tensors.end());
  for (size_t c = 0; c < 3; ++c) {
    const float* corner = model.mesh.positions.data() + 3 * c;
    model.mesh.positions.insert(model.mesh.positions.end(), {corner[0], corner[1], corner[2] - 0.5f});
  }
  model.mesh.indices.insert(model.mesh.indices.end(), {3, 5, 4}); // wound the other way
  const std::filesystem::path file_path = test::freshDir("model_loading") / "two.btfm";
  format::writeModel(file_path, model);

  engine::ModelTextureSource file(gpu.device(), format::ModelFile::open(file_path).take());
  const engine::GpuModel& gpuModel = *file.gpuModel();
  CHECK(gpuModel.inPlace()); // lavapipe imports host memory
  CHECK(gpuModel.residentPolygons() == 0);
  CHECK(file.file()->bytesRead() < std::filesystem::file_size(file_path) / 2); // the index only
  for (const engine::RenderPath path : {engine::RenderPath::Decode, engine::RenderPath::Factored}) {
    CAPTURE(engine::renderPathName(path));
    engine::BtfView front = viewFrom(20, 0, 60), back = viewFrom(200, 0, 240);
    front.path = back.path = path;
    // The front view draws A only, and reads A only; A's picture is the whole model's.
    const image::ImageData a = engine::renderView(gpu.device(), file, front);
    if (path == engine::RenderPath::Decode) {
      CHECK(gpuModel.residentPolygons() == 1);
      CHECK(gpuModel.resident(0));
      CHECK(file.file()->bytesRead() < std::filesystem::file_size(file_path)); // B's arrays are not read
    }
    const image::DiffReport ra = image::compareImages(a, engine::renderBtfModel(gpu.device(), model, front), {0, 0.0});
    CHECK(ra.maxDifference == 0);
    CHECK(codeAt(a, front, blend(1.0 / 3, 1.0 / 3, 1.0 / 3), 2) > 100); // not an empty frame
    // Turned round, B is drawn, read and decoded (Tucker), and its picture is the whole model's too.
    const image::ImageData b = engine::renderView(gpu.device(), file, back);
    CHECK(gpuModel.residentPolygons() == 2);
    const image::DiffReport rb = image::compareImages(b, engine::renderBtfModel(gpu.device(), model, back), {0, 0.0});
    CHECK(rb.maxDifference == 0);
  }
}

TEST_CASE("a polygon whose arrays are corrupt is refused when a frame first reads it, naming the file and polygon") {
  test::GpuFixture gpu;
  format::Model model = knownModel(format::Method::Tpe3, 7);
  const std::filesystem::path path = test::freshDir("model_loading_corrupt") / "one.btfm";
  format::writeModel(path, model);
  std::vector<char> bytes(std::filesystem::file_size(path));
  std::ifstream(path, std::ios::binary).read(bytes.data(), std::streamsize(bytes.size()));
  bytes[bytes.size() - 40] ^= 0x20; // in the last array: polygon 0's DC
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
  engine::ModelTextureSource file(gpu.device(), format::ModelFile::open(path).take()); // the index is whole
  try {
    (void)engine::renderView(gpu.device(), file, viewFrom(20, 0, 60));
    FAIL("a corrupt polygon was drawn");
  } catch (const Failure& f) {
    CHECK(f.error().kind == ErrorKind::Input);
    CHECK(f.error().describe() == path.string() + ": polygon 0: checksum mismatch (corrupt file)");
  }
}
