#include "tests/style/layering.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace uavplan::style {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A CMakeLists.txt without its comments (from '#' to the end of the line).
std::string cmake_code(const fs::path& file) {
  std::istringstream in(read_text(file));
  std::string out, line;
  while (std::getline(in, line)) out += line.substr(0, line.find('#')) + "\n";
  return out;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

}  // namespace

std::vector<LayeringFinding> check_layering(const fs::path& root,
                                            const std::vector<std::string>& order) {
  std::vector<std::string> layers;  // the order's layers that exist, leaves first
  for (const auto& l : order) {
    if (fs::is_directory(root / l)) layers.push_back(l);
  }
  const auto rank = [&](const std::string& l) {
    return static_cast<int>(std::find(order.begin(), order.end(), l) - order.begin());
  };
  // 1. Which layer each uavplan:: alias belongs to, and which aliases each layer links.
  const std::regex alias_re(R"(add_library\s*\(\s*uavplan::(\w+)\s+ALIAS)");
  const std::regex use_re(R"(uavplan::(\w+))");
  std::map<std::string, std::string> layer_of_alias;
  std::map<std::string, std::set<std::string>> linked;  // layer -> layers named in its CMake
  std::map<std::string, std::string> code;
  for (const auto& l : layers) {
    code[l] = fs::exists(root / l / "CMakeLists.txt") ? cmake_code(root / l / "CMakeLists.txt")
                                                      : std::string();
    for (std::sregex_iterator it(code[l].begin(), code[l].end(), alias_re), end; it != end; ++it) {
      layer_of_alias[(*it)[1]] = l;
    }
  }
  for (const auto& l : layers) {
    for (std::sregex_iterator it(code[l].begin(), code[l].end(), use_re), end; it != end; ++it) {
      const auto a = layer_of_alias.find((*it)[1]);
      if (a != layer_of_alias.end() && a->second != l) linked[l].insert(a->second);
    }
  }
  // Through the libraries it links: the transitive closure.
  for (bool grew = true; grew;) {
    grew = false;
    for (auto& [l, set] : linked) {
      const std::set<std::string> now = set;
      for (const auto& m : now) {
        for (const auto& n : linked[m]) grew |= n != l && set.insert(n).second;
      }
    }
  }
  // 2. Every include line of every source file of every layer.
  const std::regex include_re(R"(^\s*#\s*include\s*"([a-z_0-9]+)/([^"]*)\")");
  std::vector<LayeringFinding> out;
  for (const auto& l : layers) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(root / l)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".hpp" || ext == ".cpp" || ext == ".h")) {
        files.push_back(e.path());
      }
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const std::string rel = fs::relative(f, root).generic_string();
      std::istringstream in(read_text(f));
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        std::smatch m;
        if (!std::regex_search(line, m, include_re)) continue;
        const std::string target = m[1];
        if (target == l || std::find(order.begin(), order.end(), target) == order.end()) {
          continue;  // its own layer, or not a layer (a third-party or tests/ path)
        }
        const std::string path = target + "/" + std::string(m[2]);
        const std::string where = rel + ":" + std::to_string(n) + ": includes " + path + ": ";
        const auto add = [&](const std::string& why) { out.push_back({rel, n, where + why}); };
        if (rank(target) > rank(l)) {
          std::vector<std::string> below;
          for (const auto& x : order) {
            if (rank(x) <= rank(l)) below.push_back(x);
          }
          add("points up the layer list (" + target + " is above " + l + "; " + l +
              " may include " + join(below, ", ") + ")");
        }
        if (std::string(m[2]).rfind("detail/", 0) == 0) {
          add("another layer's detail/ (private to " + target + "; use its public headers)");
        }
        if (rank(target) < rank(l) && linked[l].count(target) == 0) {
          add(l + "'s library does not link uavplan::" + target + " (directly or through what " +
              l + "/CMakeLists.txt links)");
        }
      }
    }
  }
  return out;
}

}  // namespace uavplan::style
