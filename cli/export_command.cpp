#include "cli/export_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "loader/scenario_loader.hpp"
#include "record/foxglove_scene.hpp"
#include "record/mcap_writer.hpp"
#include "record/record_reader.hpp"
#include "record/run_files.hpp"

namespace uavsim::cli {
namespace {

struct Options {
  std::string record;
  std::string csv_dir;
  std::string mcap_path;
  std::string run_files_dir;
  std::optional<std::int64_t> run_id;
};

// Every run's per-run files (record/run_files.hpp) under opt.run_files_dir.
int ExportRunFiles(const record::RecordReader& reader, const Options& opt) {
  try {
    const std::vector<record::RunRow> runs = reader.Runs();
    for (const record::RunRow& run : runs) {
      record::WriteRunFiles(reader, run.run_id, opt.run_files_dir + "/" + record::RunFilesName(run));
    }
    std::cout << "exported the files of " << runs.size() << " runs of " << opt.record << " to " << opt.run_files_dir
              << "/\n";
  } catch (const std::exception& e) {
    std::cerr << "uavsim: error: export: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

int ExportCsv(const record::RecordReader& reader, const Options& opt) {
  try {
    std::filesystem::create_directories(opt.csv_dir);
    for (const std::string& table : record::RecordReader::Tables()) {
      const std::filesystem::path path = std::filesystem::path(opt.csv_dir) / (table + ".csv");
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      if (!out) throw record::RecordError(path.string() + ": cannot write");
      reader.WriteCsv(table, out);
      out.close();
      if (!out) throw record::RecordError(path.string() + ": cannot write");
    }
  } catch (const std::exception& e) {  // filesystem_error, RecordError
    std::cerr << "uavsim: error: export: " << e.what() << "\n";
    return 1;
  }
  std::cout << "exported " << record::RecordReader::Tables().size() << " tables of " << opt.record << " to "
            << opt.csv_dir << "/\n";
  return 0;
}

// The run to export: --run, or the record's only run.
std::optional<record::RunRow> ChooseRun(const record::RecordReader& reader, const Options& opt) {
  const std::vector<record::RunRow> runs = reader.Runs();
  if (opt.run_id) {
    for (const record::RunRow& r : runs) {
      if (r.run_id == *opt.run_id) return r;
    }
    std::cerr << "uavsim: error: export: " << opt.record << ": --run " << *opt.run_id
              << ": no such run (the record holds ";
    if (runs.empty())
      std::cerr << "no runs)\n";
    else
      std::cerr << "runs " << runs.front().run_id << ".." << runs.back().run_id << ")\n";
    return std::nullopt;
  }
  if (runs.size() == 1) return runs.front();
  if (runs.empty()) {
    std::cerr << "uavsim: error: export: " << opt.record << ": the record holds no run\n";
  } else {
    std::cerr << "uavsim: error: export: " << opt.record << " holds " << runs.size() << " runs (ids "
              << runs.front().run_id << ".." << runs.back().run_id << "): choose one with --run ID\n";
  }
  return std::nullopt;
}

int ExportMcap(const record::RecordReader& reader, const Options& opt) {
  const std::optional<record::RunRow> run = ChooseRun(reader, opt);
  if (!run) return 2;
  const std::string where = opt.record + ": run " + std::to_string(run->run_id);
  std::optional<core::Scenario> scenario;
  std::vector<core::StepRecord> steps;
  std::vector<core::Event> events;
  try {
    scenario = loader::LoadScenarioText(run->config_yaml, where + " config_yaml");
    steps = reader.Steps(run->run_id);
    reader.ReadDecisions(run->run_id, steps);
    events = reader.Events(run->run_id);
  } catch (const std::exception& e) {  // ConfigError, RecordError, invalid_argument
    std::cerr << "uavsim: error: export: " << where << ": " << e.what() << "\n";
    return 2;
  }
  if (steps.empty()) {
    std::cerr << "uavsim: error: export: " << where << ": no recorded steps\n";
    return 2;
  }
  const std::string tmp = opt.mcap_path + ".partial";
  std::uint64_t messages = 0;
  std::size_t channels = 0;
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp + ": cannot write");
    record::McapWriter writer(out, "", "uavsim " UAVSIM_VERSION);
    record::FoxgloveScene scene(*scenario, "run " + std::to_string(run->run_id));
    std::vector<std::uint16_t> ids;
    for (const record::SceneChannel& c : scene.Channels()) {
      const std::uint16_t schema = writer.AddSchema(c.schema_name, "jsonschema", c.schema_json);
      ids.push_back(writer.AddChannel(schema, c.topic, "json"));
    }
    channels = ids.size();
    std::size_t next_event = 0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      record::SceneStep s;
      s.step = steps[i].step;
      s.states = steps[i].states;
      s.decisions = steps[i].decisions;
      s.compute_us = steps[i].compute_us;
      // Events of the segments up to this step (and, at the last step, the rest).
      const bool last = i + 1 == steps.size();
      while (next_event < events.size() && (last || events[next_event].step <= s.step)) {
        s.events.push_back(events[next_event++]);
      }
      for (const record::SceneMessage& m : scene.Step(s)) {
        writer.Write(ids[m.channel], m.log_time_ns, m.log_time_ns, m.json);
      }
    }
    writer.Close();
    messages = writer.message_count();
    out.close();
    if (!out) throw std::runtime_error(tmp + ": cannot write");
  } catch (const std::invalid_argument& e) {
    std::filesystem::remove(tmp);
    std::cerr << "uavsim: error: export: " << where << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    std::cerr << "uavsim: error: export: " << e.what() << "\n";
    return 1;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, opt.mcap_path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    std::cerr << "uavsim: error: export: " << opt.mcap_path << ": cannot write (" << ec.message() << ")\n";
    return 1;
  }
  std::printf("exported run %lld of %s (%s, %zu steps) to %s: %llu messages on %zu channels\n",
              static_cast<long long>(run->run_id), opt.record.c_str(), run->scenario.c_str(), steps.size(),
              opt.mcap_path.c_str(), static_cast<unsigned long long>(messages), channels);
  return 0;
}

int Run(const Options& opt) {
  std::unique_ptr<record::RecordReader> reader;
  try {
    reader = std::make_unique<record::RecordReader>(opt.record);
  } catch (const record::RecordError& e) {
    std::cerr << "uavsim: error: export: " << e.what() << "\n";
    return 2;
  }
  if (opt.run_id && opt.mcap_path.empty()) {
    std::cerr << "uavsim: error: export: --run selects the run of --mcap; --csv exports every run\n";
    return 2;
  }
  int rc = 0;
  if (!opt.csv_dir.empty()) rc = ExportCsv(*reader, opt);
  if (rc == 0 && !opt.mcap_path.empty()) rc = ExportMcap(*reader, opt);
  if (rc == 0 && !opt.run_files_dir.empty()) rc = ExportRunFiles(*reader, opt);
  return rc;
}

}  // namespace

std::function<int()> AddExportCommand(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("export", "Export a run record as CSV tables, each run's files, or one run as an MCAP file");
  cmd->add_option("record", opt->record, "Run record (SQLite .db)")->required();
  auto* csv = cmd->add_option("--csv", opt->csv_dir, "Directory for <table>.csv (created if needed)");
  auto* mcap =
      cmd->add_option("--mcap", opt->mcap_path, "Write one run as an indexed MCAP file for Foxglove / Lichtblick");
  cmd->add_option("--run", opt->run_id, "Run id to export with --mcap (needed if the record holds several)");
  auto* files = cmd->add_option("--run-files", opt->run_files_dir,
                                "Directory for run-<id>/{scenario.yaml,separations.csv,events.csv,summary.json} "
                                "of every run (created if needed)");
  cmd->callback([csv, mcap, files]() {
    if (csv->count() == 0 && mcap->count() == 0 && files->count() == 0) {
      throw CLI::RequiredError("--csv, --mcap or --run-files");
    }
  });
  return [cmd, opt]() { return *cmd ? Run(*opt) : -1; };
}

}  // namespace uavsim::cli
