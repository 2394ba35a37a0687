#include "cli/export_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "record/record_reader.hpp"
#include "record/run_files.hpp"

namespace uavsim::cli {
namespace {

struct Options {
  std::string record;
  std::string csv_dir;
  std::string run_files_dir;
};

int Run(const Options& opt) {
  std::unique_ptr<record::RecordReader> reader;
  try {
    reader = std::make_unique<record::RecordReader>(opt.record);
  } catch (const record::RecordError& e) {
    std::cerr << "uavsim export: " << e.what() << "\n";
    return 2;
  }
  if (opt.csv_dir.empty() && opt.run_files_dir.empty()) {
    std::cerr << "uavsim export: give --csv DIR, --run-files DIR or both\n";
    return 2;
  }
  if (!opt.run_files_dir.empty()) {
    try {
      const std::vector<record::RunRow> runs = reader->Runs();
      for (const record::RunRow& run : runs) {
        record::WriteRunFiles(*reader, run.run_id, opt.run_files_dir + "/" + record::RunFilesName(run));
      }
      std::cout << "exported the files of " << runs.size() << " runs of " << opt.record << " to "
                << opt.run_files_dir << "/\n";
    } catch (const std::exception& e) {
      std::cerr << "uavsim export: " << e.what() << "\n";
      return 1;
    }
    if (opt.csv_dir.empty()) return 0;
  }
  try {
    std::filesystem::create_directories(opt.csv_dir);
    for (const std::string& table : record::RecordReader::Tables()) {
      const std::filesystem::path path = std::filesystem::path(opt.csv_dir) / (table + ".csv");
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      if (!out) throw record::RecordError(path.string() + ": cannot write");
      reader->WriteCsv(table, out);
      out.close();
      if (!out) throw record::RecordError(path.string() + ": cannot write");
    }
  } catch (const std::exception& e) {  // filesystem_error, RecordError
    std::cerr << "uavsim export: " << e.what() << "\n";
    return 1;
  }
  std::cout << "exported " << record::RecordReader::Tables().size() << " tables of " << opt.record << " to "
            << opt.csv_dir << "/\n";
  return 0;
}

}  // namespace

std::function<int()> AddExportCommand(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("export", "Export a run record's tables as CSV files, or each run's files");
  cmd->add_option("record", opt->record, "Run record (SQLite .db)")->required();
  cmd->add_option("--csv", opt->csv_dir, "Directory for <table>.csv (created if needed)");
  cmd->add_option("--run-files", opt->run_files_dir,
                                "Directory for run-<id>/{scenario.yaml,separations.csv,events.csv,summary.json} "
                                "of every run (created if needed)");

  return [cmd, opt]() { return *cmd ? Run(*opt) : -1; };
}

}  // namespace uavsim::cli
