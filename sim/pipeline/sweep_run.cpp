// Runs a sweep into an output folder and merges shard folders (sweep_run.h).
#include "sim/pipeline/sweep_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/progress.h"
#include "sim/core/run_meta.h"
#include "sim/pipeline/dataset_run.h"
#include "sim/pipeline/output_folder.h"
#include "sim/pipeline/sweep_plots.h"

namespace raysense::pipeline {
namespace {

namespace fs = std::filesystem;
using core::Json;

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number_text(double v) {
  if (!std::isfinite(v)) return "nan";
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string value_text(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return number_text(v.get<double>());
  return v.dump();
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        out.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

double parse_number(const std::string& s, const std::string& file, const std::string& where) {
  if (s.empty() || s == "nan") return std::numeric_limits<double>::quiet_NaN();
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size()) throw InputError(file, where, "\"" + s + "\"", "a number");
  return v;
}

// meta.json: deterministic description of the run (no wall time, no command line).
Json sweep_meta(const SweepConfig& c, const std::vector<SweepPoint>& points,
                const ShardSpec* shard) {
  Json axes = Json::array(), pts = Json::array();
  for (const SweepAxis& a : c.axes) axes.push_back({{"pointer", a.pointer}, {"label", a.label}});
  for (const SweepPoint& p : points) pts.push_back({{"index", p.index}, {"values", p.values}});
  // "format": the layout of results.csv and meta.json; shards of another layout do not merge.
  Json meta{{"kind", "sweep"}, {"format", 1},    {"tool_version", core::tool_version()},
            {"config", c.raw}, {"seed", c.seed}, {"mode", c.grid ? "grid" : "list"},
            {"axes", axes},    {"points", pts}};
  if (shard) meta["shard"] = {{"index", shard->index}, {"count", shard->count}};
  return meta;
}

std::vector<std::string> labels_of(const Json& meta) {
  std::vector<std::string> l;
  for (const auto& a : meta.at("axes")) l.push_back(a.at("label").get<std::string>());
  return l;
}

std::vector<std::vector<Json>> values_of(const Json& meta) {
  std::vector<std::vector<Json>> v;
  for (const auto& p : meta.at("points")) v.push_back(p.at("values").get<std::vector<Json>>());
  return v;
}

// results.csv, plots/ and meta.json of rows already computed.
void write_outputs(const std::string& dir, const Json& meta, const std::vector<SweepRow>& rows) {
  core::atomic_write((fs::path(dir) / "results.csv").string(),
                     results_csv(labels_of(meta), values_of(meta), rows));
  if (!meta.contains("shard")) write_sweep_plots((fs::path(dir) / "plots").string(), meta, rows);
  core::write_json_file((fs::path(dir) / "meta.json").string(), meta);
}

}  // namespace

std::string results_csv(const std::vector<std::string>& labels,
                        const std::vector<std::vector<Json>>& point_values,
                        const std::vector<SweepRow>& rows) {
  std::string csv = "point";
  for (const std::string& l : labels) csv += "," + csv_cell(l);
  csv += ",measure,quantity,x_name,x,value,unit\n";
  for (const SweepRow& r : rows) {
    csv += std::to_string(r.point);
    for (const Json& v : point_values.at(r.point)) csv += "," + csv_cell(value_text(v));
    csv += "," + csv_cell(r.measure) + "," + csv_cell(r.quantity) + "," + csv_cell(r.x_name) + "," +
           (r.x_name.empty() ? std::string() : number_text(r.x)) + "," + number_text(r.value) +
           "," + csv_cell(r.unit) + "\n";
  }
  return csv;
}

std::vector<SweepRow> read_results_csv(const std::string& path, std::size_t axis_count) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "", "no readable file", "a results.csv written by raysense sweep");
  std::string line;
  std::getline(f, line);
  std::vector<SweepRow> rows;
  for (std::size_t n = 2; std::getline(f, line); ++n) {
    const std::vector<std::string> c = split_csv_line(line);
    const std::string where = "line " + std::to_string(n);
    if (c.size() != axis_count + 7)
      throw InputError(path, where, std::to_string(c.size()) + " columns",
                       std::to_string(axis_count + 7) + " columns");
    SweepRow r;
    const double point = parse_number(c[0], path, where);
    if (!(point >= 0 && point < 1e9 && point == std::floor(point)))
      throw InputError(path, where, "point \"" + c[0] + "\"", "a point index >= 0");
    r.point = std::size_t(point);
    r.measure = c[axis_count + 1];
    r.quantity = c[axis_count + 2];
    r.x_name = c[axis_count + 3];
    r.x = parse_number(c[axis_count + 4], path, where);
    r.value = parse_number(c[axis_count + 5], path, where);
    r.unit = c[axis_count + 6];
    rows.push_back(r);
  }
  return rows;
}

SweepRunResult run_sweep(const SweepRunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const SweepConfig c = load_sweep_config(o.config_file);
  const std::vector<SweepMeasure> measures =
      parse_measures(core::JsonView(c.measures, c.file, "/measure"));
  const std::vector<SweepPoint> all = sweep_points(c);
  if (o.shard.count > int(all.size()))
    throw InputError("", "--shard", std::to_string(o.shard.count) + " shards",
                     "at most one shard per point (" + std::to_string(all.size()) + " points)");
  std::vector<SweepPoint> mine;
  for (const SweepPoint& p : all)
    if (int(p.index % std::size_t(o.shard.count)) == o.shard.index) mine.push_back(p);
  // Every point of the whole sweep is built and parsed before the folder is touched.
  for (const SweepPoint& p : all)
    for (const SweepMeasure& m : measures) check_measure(c, p, m);
  prepare_output_folder(o.out_dir, o.overwrite);
  const bool sharded = o.shard.count > 1;
  Json record_cfg{{"config_file", o.config_file}, {"config", c.raw}};
  if (sharded) record_cfg["shard"] = {{"index", o.shard.index}, {"count", o.shard.count}};
  RunRecord record(o.out_dir, record_cfg, c.seed);
  std::vector<SweepRow> rows;
  core::Progress progress("sweep", mine.size() * measures.size(), o.quiet);
  for (const SweepPoint& p : mine) {
    for (const SweepMeasure& m : measures) {
      for (SweepRow& r : run_measure(c, p, m)) rows.push_back(std::move(r));
      progress.advance();
    }
  }
  progress.finish();
  write_outputs(o.out_dir, sweep_meta(c, all, sharded ? &o.shard : nullptr), rows);
  SweepRunResult res;
  res.points_total = all.size();
  res.points_run = mine.size();
  res.rows = rows.size();
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  record.complete({{"points", res.points_run}, {"rows", res.rows}}, res.wall_time_s);
  return res;
}

SweepRunResult merge_sweep_shards(const std::vector<std::string>& shard_dirs,
                                  const std::string& out_dir, bool overwrite, bool quiet) {
  (void)quiet;
  const auto t0 = std::chrono::steady_clock::now();
  const ShardSet set = read_shard_set(shard_dirs, "sweep");
  const Json& common = set.common;
  const int count = set.count;
  if (common.value("kind", "") != "sweep")
    throw InputError(set.dirs.begin()->second + "/meta.json", "/kind",
                     "not the meta.json of a sweep shard",
                     "a folder written by raysense sweep --shard");
  std::map<int, std::vector<SweepRow>> by_shard;
  for (const auto& [idx, d] : set.dirs)
    by_shard[idx] =
        read_results_csv((fs::path(d) / "results.csv").string(), common.at("axes").size());
  // Rows in point order, each point's rows as its shard wrote them: the order of one run.
  std::vector<SweepRow> rows;
  const std::size_t points = common.at("points").size();
  for (std::size_t p = 0; p < points; ++p)
    for (const SweepRow& r : by_shard.at(int(p % std::size_t(count))))
      if (r.point == p) rows.push_back(r);
  prepare_output_folder(out_dir, overwrite);
  RunRecord record(out_dir, {{"merged_shards", shard_dirs}, {"config", common.at("config")}},
                   common.at("seed").get<uint64_t>());
  write_outputs(out_dir, common, rows);
  SweepRunResult res;
  res.points_total = res.points_run = points;
  res.rows = rows.size();
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  record.complete({{"points", res.points_run}, {"rows", res.rows}}, res.wall_time_s);
  return res;
}

}  // namespace raysense::pipeline
