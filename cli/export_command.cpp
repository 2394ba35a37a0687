#include "cli/export_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "record/record_reader.hpp"

namespace uavsim::cli {
namespace {

struct Options {
  std::string record;
  std::string csv_dir;
};

int Run(const Options& opt) {
  std::unique_ptr<record::RecordReader> reader;
  try {
    reader = std::make_unique<record::RecordReader>(opt.record);
  } catch (const record::RecordError& e) {
    std::cerr << "uavsim: error: export: " << e.what() << "\n";
    return 2;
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
    std::cerr << "uavsim: error: export: " << e.what() << "\n";
    return 1;
  }
  std::cout << "exported " << record::RecordReader::Tables().size() << " tables of " << opt.record << " to "
            << opt.csv_dir << "/\n";
  return 0;
}

}  // namespace

std::function<int()> AddExportCommand(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("export", "Export a run record's tables as CSV files");
  cmd->add_option("record", opt->record, "Run record (SQLite .db)")->required();
  cmd->add_option("--csv", opt->csv_dir, "Directory for <table>.csv (created if needed)")->required();
  return [cmd, opt]() { return *cmd ? Run(*opt) : -1; };
}

}  // namespace uavsim::cli
