#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "bench/demo.h"
#include "bench/synthetic_btf.h"
#include "format/btf_database.h"
#include "format/model_format.h"
#include "support/test_data.h"

using namespace btfx;
namespace fs = std::filesystem;

TEST_CASE("bench demo: the compression stage turns the folder's post.btfdb into post.btfm and reports its size and error") {
  const fs::path out = test::freshDir("bench_demo_compress");
  const bench::SyntheticBtfOptions data = test::smallBtf();
  format::DatabaseInfo info;
  info.grid = data.grid;
  info.mesh = test::fanMesh(2);
  format::DatabaseWriter writer(out / "post.btfdb", info);
  for (size_t i = 0; i < 2; ++i) writer.write(bench::syntheticPolygon(data, i));
  writer.commit();

  const bench::DemoStage stage = bench::compressStage(bench::demoObjectFiles(out, "postbox"));
  CHECK(stage.name.find("compress tpe3 2 polygons: ") == 0);
  CHECK(stage.name.find("bytes/polygon") != std::string::npos);
  CHECK(stage.error.find("R^2/target = ") == 0);
  CHECK(stage.milliseconds > 0);
  const format::Model model = format::readModel(out / "post.btfm").take();
  CHECK(model.polygonCount() == 2);
  CHECK(model.tensors.size() == 6);
}

TEST_CASE("bench demo: the post box keeps the demo's first file names, other objects get their own") {
  const bench::DemoObjectFiles post = bench::demoObjectFiles("d", "postbox"), can = bench::demoObjectFiles("d", "can");
  CHECK(post.capture == fs::path("d/capture"));
  CHECK(post.truth == fs::path("d/capture-truth"));
  CHECK(post.model == fs::path("d/post.btfm"));
  CHECK(post.image("novel_0") == fs::path("d/post_novel_0.png"));
  CHECK(can.capture == fs::path("d/capture-can"));
  CHECK(can.truth == fs::path("d/capture-can-truth"));
  CHECK(can.database == fs::path("d/can.btfdb"));
  CHECK(can.model == fs::path("d/can.btfm"));
}

TEST_CASE("bench demo: the stages as the console table and as report.csv") {
  const std::vector<bench::DemoStage> stages = {{"vulkan device: x", 1.5, "-"}, {"render", 20.25, "PSNR 30.0 dB"}};
  CHECK(bench::demoReportCsv(stages) == "stage,milliseconds,error\n\"vulkan device: x\",1.500000,\"-\"\n"
                                         "\"render\",20.250000,\"PSNR 30.0 dB\"\n");
  const std::string table = bench::formatDemoStages(stages);
  CHECK(table.find("stage") == 0);
  CHECK(table.find("render") != std::string::npos);
  CHECK(table.find("20.25  PSNR 30.0 dB\n") != std::string::npos);
}
