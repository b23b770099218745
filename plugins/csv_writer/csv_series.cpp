// csv_series: writes every series sample as a row of a CSV file, for quick
// looks with a spreadsheet or gnuplot. The HDF5 file stays the reference
// output; this one follows it, including on resume (rows past the checkpoint
// are dropped, exactly as in the HDF5 series).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gouge/error.hpp"
#include "gouge/plugin.hpp"
#include "gouge/writer.hpp"

namespace {
using namespace gouge;

class CsvSeries final : public Writer {
 public:
  static const ParamList& params() {
    static const ParamList p = {
        Param::string("file", "CSV file; default: the HDF5 output with .csv (relative paths: next to it)").def(""),
        Param::string("separator", "column separator").def(","),
    };
    return p;
  }
  CsvSeries(const Params& p, const Scene&) : file_(p.str("file")), sep_(p.str("separator")) {
    if (sep_.empty()) throw p.error("separator", "the separator must not be empty");
  }
  ~CsvSeries() override {
    if (f_) std::fclose(f_);
  }
  std::vector<std::string> files(const RunInfo& info) const override { return {path_for(info)}; }
  void check_resume(const RunInfo& info) const override { (void)kept_lines(path_for(info), info); }
  void open(const Scene&, const RunInfo& info) override {
    path_ = path_for(info);
    if (info.resumed_samples >= 0) {
      const std::vector<std::string> lines = kept_lines(path_, info);
      // The rows the checkpoint covers go to a new file that replaces the
      // old one only once complete: a full disk leaves the old one as it was.
      const std::string tmp = path_ + ".tmp";
      f_ = std::fopen(tmp.c_str(), "w");
      if (!f_) throw failure("cannot write '" + tmp + "'");
      for (const auto& l : lines) std::fprintf(f_, "%s\n", l.c_str());
      const bool ok = std::fflush(f_) == 0 && !std::ferror(f_);
      const int err = errno;
      std::fclose(f_);
      f_ = nullptr;
      if (!ok || std::rename(tmp.c_str(), path_.c_str()) != 0) {
        if (!ok) errno = err;
        std::remove(tmp.c_str());
        throw failure("cannot rewrite '" + path_ + "' for the resume");
      }
      f_ = std::fopen(path_.c_str(), "a");
      if (!f_) throw failure("cannot write '" + path_ + "'");
    } else {
      f_ = std::fopen(path_.c_str(), "w");
      if (!f_) throw failure("cannot write '" + path_ + "'");
      std::fprintf(f_, "%s\n", header(info).c_str());
    }
  }
  void write_sample(const Scene&, const std::vector<double>& row) override {
    for (std::size_t i = 0; i < row.size(); ++i) std::fprintf(f_, "%s%.17g", i ? sep_.c_str() : "", row[i]);
    std::fputc('\n', f_);
  }
  // Rows are buffered by stdio: a write error (a full disk) shows at the
  // latest here, with the reason, and ends the run.
  void flush() override {
    if (f_ && (std::fflush(f_) != 0 || std::ferror(f_))) throw failure("cannot write '" + path_ + "'");
  }
  void close() override {
    if (!f_) return;
    const bool ok = std::fflush(f_) == 0 && !std::ferror(f_);
    const int err = errno;
    const bool closed = std::fclose(f_) == 0;
    f_ = nullptr;
    if (!ok || !closed) {
      if (!ok) errno = err;
      throw failure("cannot write '" + path_ + "'");
    }
  }

 private:
  // The file: `file` relative to the output's directory, or the output with .csv.
  std::string path_for(const RunInfo& info) const {
    namespace fs = std::filesystem;
    fs::path out(info.output_path);
    fs::path path = file_.empty() ? fs::path(out).replace_extension(".csv") : fs::path(file_);
    if (path.is_relative() && !file_.empty()) path = out.parent_path() / path;
    return path.string();
  }
  std::string header(const RunInfo& info) const {
    std::string h;
    for (std::size_t i = 0; i < info.series.size(); ++i)
      h += (i ? sep_ : "") + info.series[i].name + (info.series[i].unit.empty() ? "" : " [" + info.series[i].unit + "]");
    return h;
  }
  // On a resume: the header and the rows the checkpoint covers, read from
  // `path` (which must hold at least those, under the same columns).
  std::vector<std::string> kept_lines(const std::string& path, const RunInfo& info) const {
    std::ifstream in(path);
    if (!in) throw Error("csv_series: cannot resume: '" + path + "' is missing");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    if (lines.empty() || lines[0] != header(info)) throw Error("csv_series: cannot resume: '" + path + "' has other columns");
    if (static_cast<std::int64_t>(lines.size()) - 1 < info.resumed_samples)
      throw Error("csv_series: cannot resume: '" + path + "' has fewer rows than the checkpoint");
    lines.resize(static_cast<std::size_t>(info.resumed_samples) + 1);
    return lines;
  }
  static Error failure(const std::string& what) {
    return Error("csv_series: " + what + (errno ? std::string(": ") + std::strerror(errno) : std::string()));
  }

  std::string file_, sep_, path_;
  std::FILE* f_ = nullptr;
};

void register_components(ComponentRegistry& r) {
  r.add_writer<CsvSeries>("csv_series", "every series sample as a CSV row");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info =
      gouge::make_plugin_info("csv_writer", "0.1.0", "CSV output of the series", &register_components);
  return &info;
}
