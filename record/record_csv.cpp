// RecordReader::WriteCsv: tables as CSV for `uavsim export`.
#include <algorithm>
#include <array>
#include <charconv>
#include <stdexcept>

#include "record/reader_impl.hpp"
#include "record/record_reader.hpp"

namespace uavsim::record {
namespace {

std::string Field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// sqlite3_column_text prints reals with 15 digits; the record keeps all 17.
std::string Real(double v) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), r.ptr);
}

}  // namespace

void RecordReader::WriteCsv(const std::string& table, std::ostream& out) const {
  const auto& tables = Tables();
  if (std::find(tables.begin(), tables.end(), table) == tables.end()) {
    throw std::invalid_argument("RecordReader::WriteCsv: no table '" + table + "' in the run record schema");
  }
  if (table == "monitor_notes" && !impl_->db.TableExists(table)) {  // a record older than the table
    out << "run_id,wall_time_s,agents_lost,rejected_samples\n";
    return;
  }
  // The table name is one of the fixed list above, never user text.
  Statement s(impl_->db, "SELECT * FROM " + table + (table == "meta" ? " ORDER BY key" : ""));
  for (int i = 0; i < s.Columns(); ++i) out << (i ? "," : "") << Field(s.ColumnName(i));
  out << "\n";
  while (s.Step()) {
    for (int i = 0; i < s.Columns(); ++i) {
      if (i) out << ',';
      switch (s.ColumnType(i)) {
        case SQLITE_NULL: break;
        case SQLITE_INTEGER: out << s.Int(i); break;
        case SQLITE_FLOAT: out << Real(s.Real(i)); break;
        default: out << Field(s.Text(i)); break;
      }
    }
    out << "\n";
  }
  if (!out) throw RecordError(path_ + ": writing table " + table + " as CSV failed");
}

}  // namespace uavsim::record
