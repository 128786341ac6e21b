// Presets: embedded text equals the files, thesis values, unknown names, merge-patch overrides.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "sensors/radar/presets.h"
#include "sim/core/error.h"

using namespace raysense;
using namespace raysense::radar;

TEST_CASE("embedded presets are byte-identical to sensors/radar/presets/*.json",
          "[radar][preset]") {
  for (const std::string& name : radar_preset_names()) {
    std::ifstream f(std::string(RAYSENSE_SOURCE_DIR) + "/sensors/radar/presets/" + name + ".json");
    REQUIRE(f);
    std::stringstream ss;
    ss << f.rdbuf();
    CHECK(radar_preset_text(name) == ss.str());
  }
  CHECK(radar_preset_names().size() == 3);
}

TEST_CASE("every preset loads and validates", "[radar][preset]") {
  for (const std::string& name : radar_preset_names()) {
    INFO(name);
    const RadarConfig c = load_radar_preset(name);
    CHECK(c.name == name);
    CHECK(c.range_bins() > 0);
  }
}

TEST_CASE("Navtech preset matches RADIATE's range grid and scan", "[radar][preset]") {
  const RadarConfig c = load_radar_preset("navtech_cts350x");
  // RADIATE SDK config: range_res 0.173611 m, 576 cells, 400 azimuths (1e-6 m: the bandwidth
  // is written with 10 significant digits).
  CHECK(c.range_bin_m() == Approx(0.173611).margin(1e-6));
  CHECK(c.range_bins() == 576);
  CHECK(c.scan.azimuth_count == 400);
  CHECK(c.scan.azimuth_step_deg() == Approx(0.9));
  CHECK(c.tx_antenna.peak_gain_dbi == Approx(39.2).margin(0.1));
}

TEST_CASE("300 GHz preset carries the thesis heights and antenna", "[radar][preset]") {
  const RadarConfig c = load_radar_preset("uob_300ghz");
  // Thesis tab:300ghz_radar.
  CHECK(c.tx_position_m.z() == Approx(0.695));
  REQUIRE(c.receivers.size() == 3);
  CHECK(c.receivers[0].position_m.z() == Approx(0.945));
  CHECK(c.receivers[1].position_m.z() == Approx(0.785));
  CHECK(c.receivers[2].position_m.z() == Approx(0.410));
  CHECK(c.tx_antenna.peak_gain_dbi == Approx(39.0));
  CHECK(c.range_bin_m() == Approx(0.0075).margin(0.00005));  // 0.75 cm (rounded in the thesis)
  CHECK_FALSE(c.scan.full_rotation);
  const RadarConfig d = load_radar_preset("uob_150ghz");
  CHECK(d.range_bin_m() == Approx(0.025).margin(0.0005));
  CHECK(d.tx_power_w == Approx(0.015));
  CHECK(d.tx_antenna.peak_gain_dbi == Approx(29.0));
}

TEST_CASE("unknown preset lists the known ones", "[radar][preset]") {
  CHECK_THROWS_WITH(load_radar_preset("navtech"),
                    Catch::Contains("navtech_cts350x") && Catch::Contains("uob_300ghz"));
}

TEST_CASE("overrides merge onto a preset and stay strict", "[radar][preset]") {
  const auto ok = core::Json::parse(
      R"({"receiver_chain": {"noise_figure_db": 8}, "scan": {"rotation_rate_hz": 2},
          "waveform": {"chirps_per_azimuth": 1}})");
  const RadarConfig c = load_radar_preset("navtech_cts350x", core::JsonView(ok, "ov.json"));
  CHECK(c.noise_figure_db == 8.0);
  CHECK(c.scan.rotation_rate_hz == 2.0);
  CHECK(c.system_loss_db == 3.0);  // untouched keys keep the preset's values
  CHECK(c.resolved["receiver_chain"]["noise_figure_db"] == 8);
  // The ADC full scale: the preset's, removed by a null (a linear receiver), bounded.
  CHECK(c.adc_full_scale_dbw == -102.0);
  const auto linear = core::Json::parse(R"({"receiver_chain": {"adc_full_scale_dbw": null}})");
  CHECK_FALSE(
      load_radar_preset("navtech_cts350x", core::JsonView(linear, "ov.json")).adc_saturates());
  const auto loud = core::Json::parse(R"({"receiver_chain": {"adc_full_scale_dbw": 90}})");
  CHECK_THROWS_WITH(
      load_radar_preset("navtech_cts350x", core::JsonView(loud, "ov.json")),
      Catch::Contains("/receiver_chain/adc_full_scale_dbw") && Catch::Contains("[-250, 50] dBW"));

  const auto typo = core::Json::parse(R"({"receiver_chain": {"noise_figure": 8}})");
  try {
    load_radar_preset("navtech_cts350x", core::JsonView(typo, "ov.json"));
    FAIL("expected InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == "ov.json");
    CHECK(e.location() == "/receiver_chain/noise_figure");
  }
  // Switching the scan mode replaces the scan object (the full-rotation keys would be invalid).
  const auto sector = core::Json::parse(R"({"scan": {"mode": "sector", "start_az_deg": -10,
      "stop_az_deg": 10, "azimuth_count": 21, "scan_rate_deg_s": 20}})");
  CHECK_FALSE(
      load_radar_preset("navtech_cts350x", core::JsonView(sector, "ov.json")).scan.full_rotation);
  // Null deletes (RFC 7386): the clutter floor without its optional min_range_m.
  const auto del = core::Json::parse(R"({"background_clutter": {"min_range_m": null}})");
  CHECK_FALSE(load_radar_preset("navtech_cts350x", core::JsonView(del, "ov.json"))
                  .resolved["background_clutter"]
                  .contains("min_range_m"));
  // A given peak gain replaces the preset's efficiency-derived one.
  const auto gain = core::Json::parse(R"({"transmitter": {"antenna": {"peak_gain_dbi": 30}}})");
  CHECK(load_radar_preset("navtech_cts350x", core::JsonView(gain, "ov.json"))
            .tx_antenna.peak_gain_dbi == 30.0);
  // A cut switching type drops the old type's keys.
  const auto table = core::Json::parse(
      R"({"transmitter": {"antenna": {"azimuth": {"type": "table", "points": [[-5, -30], [0, 0], [5, -30]]}}}})");
  const RadarConfig t = load_radar_preset("navtech_cts350x", core::JsonView(table, "ov.json"));
  CHECK(t.tx_antenna.azimuth.type == CutType::kTable);
}

TEST_CASE("whole-config check catches chirps that overrun the azimuth dwell", "[radar][preset]") {
  // 8 x 125 us = 1 ms > 625 us per azimuth at 4 Hz x 400.
  const auto j = core::Json::parse(R"({"waveform": {"chirps_per_azimuth": 8}})");
  try {
    load_radar_preset("navtech_cts350x", core::JsonView(j, "ov.json"));
    FAIL("expected InputError");
  } catch (const InputError& e) {
    CHECK(e.location() == "/waveform/chirps_per_azimuth");
  }
}
