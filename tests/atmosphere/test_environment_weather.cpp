// The one scene-environment -> Weather mapping (sensors/atmosphere/environment_weather.h): it
// agrees with the weather-string path for every scenario (the twin it replaced could drift), the
// sky temperature comes from the atmosphere's model unless the scene gives it, and the valid
// ranges are the atmosphere's, reported at the scene key's pointer.
#include <catch2/catch.hpp>

#include "sensors/atmosphere/environment_weather.h"
#include "sim/core/error.h"

using namespace raysense;
using namespace raysense::atmosphere;

TEST_CASE("scene environments map to the same Weather as the weather strings",
          "[atmosphere][weather]") {
  struct Case {
    const char* weather;
    double rain, fog, snow;
    const char* spec;
  };
  for (const Case& c : {Case{"sunny", 0, 0, 0, "sunny"}, Case{"overcast", 0, 0, 0, "overcast"},
                        Case{"night", 0, 0, 0, "night"}, Case{"rain", 7, 0, 0, "rain:7"},
                        Case{"fog", 0, 0.25, 0, "fog:0.25g"}, Case{"snow", 0, 0, 2, "snow:2"}}) {
    INFO(c.spec);
    scenes::Environment e;
    e.weather = c.weather;
    e.rain_rate_mm_h = c.rain;
    e.fog_lwc_g_m3 = c.fog;
    e.snow_rate_mm_h = c.snow;
    e.air_temperature_K = 280.0;
    e.humidity_percent = 70.0;
    e.pressure_hpa = 990.0;
    WeatherOverrides o;
    o.air_temperature_K = 280.0;
    o.relative_humidity_percent = 70.0;
    o.pressure_hpa = 990.0;
    const Weather a = weather_for_environment(e, "s.json");
    const Weather b = apply_overrides(parse_weather(c.spec, "--weather"), o, "");
    CHECK(a.scenario == b.scenario);
    CHECK(a.rain_rate_mm_h == b.rain_rate_mm_h);
    CHECK(a.fog_liquid_water_g_m3 == b.fog_liquid_water_g_m3);
    CHECK(a.snow_rate_mm_h == b.snow_rate_mm_h);
    CHECK(a.cloud_cover_fraction == b.cloud_cover_fraction);
    CHECK(a.air_temperature_K == b.air_temperature_K);
    CHECK(a.water_vapour_density_g_m3 == b.water_vapour_density_g_m3);
    CHECK(a.sky_temperature_K == b.sky_temperature_K);  // the one model, not a scene default
  }
}

TEST_CASE("a scene's sky temperature overrides the model, and its ranges are the atmosphere's",
          "[atmosphere][weather]") {
  scenes::Environment e;
  e.sky_temperature_K = 250.0;
  CHECK(weather_for_environment(e, "s.json").sky_temperature_K == 250.0);
  e.sky_temperature_K.reset();
  e.air_temperature_K = 340.0;  // above apply_overrides' 333.15 K
  try {
    weather_for_environment(e, "s.json");
    FAIL("340 K accepted");
  } catch (const InputError& err) {
    CHECK(err.file() == "s.json");
    CHECK(err.location() == "/environment/air_temperature_K");
  }
}
