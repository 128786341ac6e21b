// `raysense train detector` and `raysense detect --model` end to end: train briefly on the
// bundled real RADIATE frames 1-2 (calibration set; plumbing only, no accuracy is claimed
// here), write a model folder, detect with it, and score the detections with `eval` — the
// output format is the classical detector's. LibTorch builds only.
#include <catch2/catch.hpp>

#include <algorithm>

#include "test_cli_common.h"

using namespace clitest;

#ifdef RAYSENSE_TEST_HAVE_CNN
TEST_CASE("train detector -> detect --model -> eval on the RADIATE fog sample",
          "[cli][detect][cnn]") {
  TempDir t("learned");
  const std::string model = (t / "model").string(), det = (t / "det.json").string();
  // 144 px input (downsample 8) and 2 epochs: seconds, not minutes.
  RunResult r = run_raysense(
      "-q train detector --data validation/data/radiate_fog_6_0 --frames 1 2 --downsample 8 "
      "--epochs 2 --seed 5 -o " +
      sh_quote(model));
  INFO(r.err);
  REQUIRE(r.status == 0);
  for (const char* f : {"model.pt", "model.json", "curve.csv", "curve.png"})
    CHECK(fs::exists(t / "model" / f));
  CHECK_FALSE(fs::exists(t / "model" / "train.ckpt"));  // removed once the model is written
  const std::string curve = read_text(t / "model" / "curve.csv");
  CHECK(starts_with(curve, "epoch,train_loss,validation_ap50"));
  CHECK(std::count(curve.begin(), curve.end(), '\n') == 3);  // header + 2 epochs
  r = run_raysense("-q detect --model " + sh_quote(model) +
                   " validation/data/radiate_fog_6_0 --frames 1 2 -o " + sh_quote(det));
  INFO(r.err);
  REQUIRE(r.status == 0);
  r = run_raysense("-q eval --gt validation/data/radiate_fog_6_0 --pred " + sh_quote(det) +
                   " --iou 0.3");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(contains(r.out, "frames 2"));         // the frames detect listed, with their ground truth
  CHECK(contains(r.out, "ground truths 4"));  // 2 objects (car, bus) in each of frames 1, 2
  // Same seed, same thread count: the same model bytes.
  r = run_raysense(
      "-q train detector --data validation/data/radiate_fog_6_0 --frames 1 2 --downsample 8 "
      "--epochs 2 --seed 5 -o " +
      sh_quote((t / "again").string()));
  REQUIRE(r.status == 0);
  CHECK(read_text(t / "again" / "model.pt") == read_text(t / "model" / "model.pt"));
  // Bad input: exit 2 naming the flag.
  r = run_raysense("-q train detector --data validation/data/radiate_fog_6_0 --downsample 7 -o " +
                   sh_quote((t / "bad").string()));
  CHECK(r.status == 2);
  CHECK(contains(r.err, "--downsample"));
  r = run_raysense("-q detect --model " + sh_quote((t / "nomodel").string()) +
                   " validation/data/radiate_fog_6_0 -o " + sh_quote(det));
  CHECK(r.status == 2);
}
#endif

#ifdef RAYSENSE_TEST_HAVE_CNN
// The same chain on POL-LWIR: a 2-sequence `dataset pol_lwir` render (day + night, 1 frame each),
// `train detector --sensor lwir --stack IQU`, `detect --model` on one sequence, `eval` against its
// COCO boxes, pooled over both sequences; sensor / stack mismatches exit 2 naming what is wrong.
TEST_CASE("train detector --sensor lwir -> detect --model -> eval on a pol_lwir render",
          "[cli][detect][cnn][lwir_det]") {
  TempDir t("learned_lwir");
  write_text(t / "lw.json", R"({"seed": 4, "sequences": 2, "frames_per_sequence": 1,
    "weather": {"sunny": 1, "night": 1}, "scenario": {"layouts": {"straight": 1}, "actors": [3, 5]}})");
  RunResult r = run_raysense("-q dataset pol_lwir " + sh_quote((t / "lw.json").string()) + " -o " +
                             sh_quote((t / "data").string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::vector<std::string> seqs;
  for (const auto& e : fs::directory_iterator(t / "data"))
    if (e.is_directory()) seqs.push_back(e.path().string());
  std::sort(seqs.begin(), seqs.end());
  REQUIRE(seqs.size() == 2);
  const std::string model = (t / "model").string();
  r = run_raysense("-q train detector --sensor lwir --stack IQU --data " +
                   sh_quote((t / "data").string()) + " --val-fraction 0 --epochs 1 -o " +
                   sh_quote(model));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string spec = read_text(t / "model" / "model.json");
  CHECK(contains(spec, "\"stack\": \"IQU\""));
  CHECK(contains(spec, "\"in_channels\": 3"));
  std::string preds, gts;
  for (std::size_t k = 0; k < seqs.size(); ++k) {
    const std::string det = (t / ("det" + std::to_string(k) + ".json")).string();
    r = run_raysense("-q detect --model " + sh_quote(model) + " " + sh_quote(seqs[k]) + " -o " +
                     sh_quote(det));
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_FALSE(contains(read_text(det), "centre_m"));  // image boxes: no metric members
    preds += " " + sh_quote(det);
    gts += " " + sh_quote(seqs[k]);
  }
  r = run_raysense("-q eval --pred" + preds + " --gt" + gts + " --iou 0.5");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(contains(r.out, "frames 2"));  // one frame of each sequence, pooled
  CHECK_FALSE(contains(r.out, "ground truths 0 "));
  // Mismatches: exit 2 naming the flag / folder.
  r = run_raysense("-q train detector --sensor radar --stack IQU --data " +
                   sh_quote((t / "data").string()) + " -o " + sh_quote((t / "bad").string()));
  CHECK(r.status == 2);
  CHECK(contains(r.err, "--stack"));
  r = run_raysense("-q train detector --sensor lwir --stack IQU --downsample 2 --data " +
                   sh_quote((t / "data").string()) + " -o " + sh_quote((t / "bad").string()));
  CHECK(r.status == 2);
  CHECK(contains(r.err, "--downsample"));
  r = run_raysense("-q detect --model " + sh_quote(model) + " validation/data/radiate_fog_6_0 -o " +
                   sh_quote((t / "x.json").string()));
  CHECK(r.status == 2);
  CHECK(contains(r.err, "stack IQU"));
  CHECK_FALSE(fs::exists(t / "x.json"));  // nothing written
  r = run_raysense("-q detect --model models/radiate_centre_syn " + sh_quote(seqs[0]) + " -o " +
                   sh_quote((t / "x.json").string()));
  CHECK(r.status == 2);
  CHECK(contains(r.err, "LWIR stack folder"));
  r = run_raysense("-q eval --pred" + preds + " --gt " + sh_quote(seqs[0]));
  CHECK(r.status == 2);  // one --gt per --pred
}
#endif
