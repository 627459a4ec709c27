#include "io/csv_writer.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "io/counted.hpp"

namespace gs::io {

namespace {

std::string header_line(const std::vector<std::string>& header) {
  std::string line;
  for (std::size_t i = 0; i < header.size(); ++i) line += (i ? "," : "") + header[i];
  return line;
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& file, std::size_t columns, OutputFile::Mode mode)
    : path_(file), out_(file, mode), columns_(columns) {}

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& header,
                     const std::string& comment)
    : CsvWriter(file, header.size(), OutputFile::Mode::Truncate) {
  std::string head = comment.empty() ? "" : "# " + comment + '\n';
  out_.write(head + header_line(header) + '\n');
}

CsvWriter CsvWriter::continued(const std::filesystem::path& file, const std::vector<std::string>& header,
                               std::size_t rows) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("cannot read {} to continue it", file.string()));
  std::string kept, line;
  bool in_header = true;
  std::size_t found = 0;
  while ((in_header || found < rows) && std::getline(in, line)) {
    if (in_header && !line.empty() && line.front() == '#') {
      kept += line + '\n';
      continue;
    }
    if (in_header) {
      if (line != header_line(header))
        throw std::runtime_error(fmt::format("{}: its columns are not those of this run", file.string()));
      in_header = false;
    } else {
      ++found;
    }
    kept += line + '\n';
  }
  if (in_header) throw std::runtime_error(fmt::format("{}: no header line", file.string()));
  if (found < rows)
    throw std::runtime_error(fmt::format("{}: {}, fewer than the {} of the checkpoint the run resumes from",
                                         file.string(), counted(found, "row"), rows));
  in.close();
  // The kept part replaces the file whole, so that a failure here loses nothing.
  replace_file(file, kept);
  return CsvWriter(file, header.size(), OutputFile::Mode::Append);
}

void CsvWriter::row(std::initializer_list<double> values) { row(std::vector<double>(values)); }

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_)
    throw std::logic_error(fmt::format("{}: row of {} values for {} columns", path_.string(), values.size(), columns_));
  line_.clear();
  for (std::size_t i = 0; i < values.size(); ++i) fmt::format_to(std::back_inserter(line_), "{}{:.10g}", i ? "," : "", values[i]);
  line_ += '\n';
  out_.write(line_);
}

}  // namespace gs::io
