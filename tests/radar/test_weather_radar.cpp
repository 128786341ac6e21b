// Weather in the radar: two-way specific attenuation along every path, and rain volume clutter
// whose background level rises with the rain rate.
#include <catch2/catch.hpp>

#include <algorithm>

#include "radar_test_fixture.h"
#include "sensors/atmosphere/environment_weather.h"
#include "sensors/atmosphere/radar_attenuation.h"
#include "sensors/atmosphere/weather.h"

using namespace raysense;
using namespace raysense::radar;
using namespace raysense::testing;
using core::Vec3d;

TEST_CASE("a trihedral at 50 m loses 2 gamma R in rain (clutter off)") {
  const RadarConfig cfg = navtech(sector_scan(0, 0, 1));
  const double f = cfg.waveform.centre_frequency_hz();
  const int bin = 288;  // 50 m on a bin centre
  const double R = bin * cfg.range_bin_m();
  World w;
  w.objects.push_back(trihedral_facing(0.05f, Vec3d(R, 0, 0), Vec3d::Zero()));
  const TracingConfig tr = fine_tracing(0.002, -1.0);
  for (double rate : {25.0, 50.0}) {
    // gamma through the scene path: a scene's environment -> the one Weather mapping -> the
    // attenuation model (tests/pipeline/test_radar_weather.cpp runs the whole scene file).
    scenes::Environment env;
    env.weather = "rain";
    env.rain_rate_mm_h = rate;
    const auto weather = atmosphere::weather_for_environment(env, "test");
    const double gamma =
        atmosphere::radar_attenuation_db_km(f, weather, atmosphere::Polarisation::kHorizontal)
            .total_db_km();
    const double clear = target_power(render(w, cfg, tr), 0, bin);
    const double rain = target_power(render(w, cfg, tr, {}, {}, gamma), 0, bin);
    const double loss_db = 10 * std::log10(clear / rain);
    INFO("rain " << rate << " mm/h: gamma " << gamma << " dB/km, loss " << loss_db
                 << " dB, 2 gamma R " << 2 * gamma * R / 1000 << " dB");
    // The attenuation is applied per path analytically, so the loss is exact up to the
    // triple-bounce path being the few cm inside the trihedral longer than 2R (< 0.002 dB;
    // measured agreement 1e-5 dB): 0.005 dB.
    CHECK(loss_db == Approx(2 * gamma * R / 1000).margin(0.005));
  }
}

TEST_CASE("rain volume clutter raises the background monotonically with rain rate") {
  // An empty scene: the only returns are rain drops (plus noise). Median bin power over 10-90 m
  // and 10 azimuths must grow with the rate (eta ~ R^1.x, attenuation too weak at 90 m to undo it).
  const RadarConfig cfg = navtech(sector_scan(-4.5, 4.5, 10));
  const double f = cfg.waveform.centre_frequency_hz();
  World empty;
  TracingConfig tr;
  tr.clutter_scatterers_per_cell = 8;
  double previous = 0;
  for (double rate : {0.0, 2.0, 10.0, 50.0}) {
    std::optional<atmosphere::HydrometeorClutter> drops;
    double gamma = 0;
    if (rate > 0) {
      drops = atmosphere::HydrometeorClutter::rain(f, rate, 288.15);
      gamma = atmosphere::radar_attenuation_db_km(
                  f, atmosphere::parse_weather("rain:" + std::to_string(rate), "t"),
                  atmosphere::Polarisation::kHorizontal)
                  .total_db_km();
    }
    const RadarFrame fr = render(empty, cfg, tr, {}, {}, gamma, drops);
    std::vector<float> v;
    const int b0 = int(10 / cfg.range_bin_m()), b1 = int(90 / cfg.range_bin_m());
    for (int b = b0; b < b1; ++b)
      for (int k = 0; k < fr.azimuth_count; ++k) v.push_back(fr.power_w[0].at<float>(b, k));
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    const double median = v[v.size() / 2];
    INFO("rain " << rate << " mm/h: median background " << 10 * std::log10(median) << " dBW");
    CHECK(median > previous * 1.2);  // strictly rising, by more than the median's sampling noise
    previous = median;
  }
}
