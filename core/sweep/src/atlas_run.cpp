// atlas.run (what made an atlas, for --resume) and the streamed atlas.csv (atlas_run.h).
#include "gaitscope/sweep/atlas_run.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>

#include "gaitscope/params/version.h"

using namespace gaitscope::analysis;

namespace fs = std::filesystem;

namespace gaitscope::sweep {
namespace {

constexpr std::string_view kSeparator = " = ";
constexpr std::size_t kCsvChunk = 1 << 20; // bytes buffered between writes

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

[[noreturn]] void writeFailed(const fs::path& path, int error) {
  throw AtlasWriteError("cannot write " + path.string() + ": " +
                        (error ? std::strerror(error) : "write error"));
}

std::vector<std::pair<std::string, std::string>> parseRun(std::string_view text) {
  std::vector<std::pair<std::string, std::string>> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    if (line.empty() || line.front() == '#')
      continue;
    const std::size_t at = line.find(kSeparator);
    if (at == std::string_view::npos)
      lines.emplace_back(std::string(line), "");
    else
      lines.emplace_back(std::string(line.substr(0, at)),
                         std::string(line.substr(at + kSeparator.size())));
  }
  return lines;
}

} // namespace

std::string atlasRunText(const AtlasGrid& grid, const CheckOptions& check) {
  std::string text =
      "# gaitscope atlas: what made this atlas (gaitscope atlas --resume reads it)\n";
  const auto line = [&](const std::string& name, const std::string& value) {
    text.append(name).append(kSeparator).append(value).push_back('\n');
  };
  line("format", "1");
  line("gaitscope version", std::string(params::kVersion));
  for (std::size_t a = 0; a < grid.axes().size(); ++a) {
    const SweepAxis& axis = grid.axes()[a];
    line("sweep " + std::to_string(a + 1), axis.key + "=" + formatAtlasNumber(axis.minimum) + ":" +
                                               formatAtlasNumber(axis.maximum) + ":" +
                                               std::to_string(axis.count));
  }
  line("normative data", check.reference ? "read" : "(none)");
  line("reference class",
       check.referenceClass.empty() ? "(nearest to the walk's speed)" : check.referenceClass);
  line("max gps deg", check.maxGpsDeg ? formatAtlasNumber(*check.maxGpsDeg) : "(none)");
  const AtlasChunking chunking = chunkingFor(grid.cellCount());
  line("cells", std::to_string(chunking.cells));
  line("chunk cells", std::to_string(chunking.chunkCells));
  for (const std::string& entry : configurationLines(grid.base())) {
    const std::size_t equals = entry.find('=');
    line("base " + entry.substr(0, equals), entry.substr(equals + 1));
  }
  return text;
}

std::vector<std::string> atlasRunDifferences(std::string_view there, std::string_view here) {
  const auto a = parseRun(there), b = parseRun(here);
  std::map<std::string, std::string> inA(a.begin(), a.end()), inB(b.begin(), b.end());
  std::vector<std::string> differences;
  const auto describe = [](const std::map<std::string, std::string>& in, const std::string& name) {
    const auto found = in.find(name);
    return found == in.end() ? std::string("(none)") : found->second;
  };
  std::vector<std::string> names;
  for (const auto& [name, value] : b)
    names.push_back(name);
  for (const auto& [name, value] : a)
    if (!inB.count(name))
      names.push_back(name);
  for (const std::string& name : names) {
    const std::string x = describe(inA, name), y = describe(inB, name);
    if (x != y)
      differences.push_back(name + ": " + x + " in the folder, " + y + " now");
  }
  return differences;
}

void writeAtlasCsv(const fs::path& path, const AtlasGrid& grid, const AtlasCellStore& store) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file)
    writeFailed(path, errno);
  std::string text = atlasCsvHeader(grid) + "\n";
  const auto flush = [&] {
    if (!text.empty() && std::fwrite(text.data(), 1, text.size(), file.get()) != text.size())
      writeFailed(path, errno);
    text.clear();
  };
  AtlasCellReader reader(store);
  reader.rows(0, grid.cellCount(),
              [&](std::int64_t cell, std::span<const double> values, const AtlasCellText& row) {
                appendAtlasCsvRow(text, grid, cell, values, row);
                if (text.size() > kCsvChunk)
                  flush();
              });
  flush();
  if (std::fflush(file.get()) != 0 || std::ferror(file.get()))
    writeFailed(path, errno);
  if (std::fclose(file.release()) != 0)
    writeFailed(path, errno);
}

} // namespace gaitscope::sweep
