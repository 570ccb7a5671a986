#include "core/ground/external.h"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <system_error>

#include "core/ground/external_abi.h"

namespace pddl::core {

namespace {

namespace fs = std::filesystem;

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// The path of library `name`, or "" if not found; `tried` lists what was tried.
std::string find_library(const std::string& name, const ExternalSearch& search,
                         std::vector<std::string>& tried) {
  if (name.find('/') != std::string::npos) {
    fs::path p(name);
    if (p.is_relative()) p = fs::path(search.domain_dir.empty() ? "." : search.domain_dir) / p;
    tried.push_back(p.string());
    return is_file(p) ? p.string() : "";
  }
  for (const std::string& dir : external_search_dirs(search)) {
    for (const std::string& file : external_library_file_names(name)) {
      fs::path c = fs::path(dir) / file;
      tried.push_back(c.string());
      if (is_file(c)) return c.string();
    }
  }
  return "";
}

struct Library {
  std::string path;
  std::shared_ptr<void> handle;  // null when loading failed (already reported)
};

}  // namespace

std::vector<std::string> external_search_dirs(const ExternalSearch& search) {
  std::vector<std::string> dirs;
  for (const std::string& d : search.dirs) {
    if (!d.empty()) dirs.push_back(d);
  }
  if (!search.domain_dir.empty()) dirs.push_back(search.domain_dir);
  if (search.use_environment) {
    if (const char* env = std::getenv("PDDL_EXTERNAL_PATH")) {
      std::stringstream ss(env);
      std::string item;
      while (std::getline(ss, item, ':')) {
        if (!item.empty()) dirs.push_back(item);
      }
    }
  }
#ifdef PDDL_DEFAULT_EXTERNAL_DIR
  dirs.push_back(PDDL_DEFAULT_EXTERNAL_DIR);
#endif
  return dirs;
}

std::vector<std::string> external_library_file_names(const std::string& name) {
  return {"lib" + name + ".so", name + ".so", name};
}

std::string external_symbol_name(const std::string& function) {
  std::string s = "pddl_ext_";
  for (char c : function) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

bool refuse_external_code(const SymbolTable& symbols, DiagnosticSink& sink) {
  std::string first_library;
  for (const ExternalSymbol& x : symbols.externals) {
    if (!x.library.empty()) {
      first_library = x.library;
      break;
    }
  }
  std::vector<std::string> reported;
  for (const ExternalSymbol& x : symbols.externals) {
    std::string lib = x.library.empty() ? first_library : x.library;
    if (std::find(reported.begin(), reported.end(), lib) != reported.end()) continue;
    reported.push_back(lib);
    sink.error(x.loc, "external function '" + x.name + "' needs code from library '" + lib +
                          "', and --no-external forbids loading any");
  }
  return symbols.externals.empty();
}

bool bind_externals(const SymbolTable& symbols, const ExternalSearch& search,
                    DiagnosticSink& sink, Task& task) {
  task.externals.assign(symbols.externals.size(), ExternalFunction{});
  // A function declared before any (:library ...) uses the block's first library.
  std::string first_library;
  for (const ExternalSymbol& x : symbols.externals) {
    if (!x.library.empty()) {
      first_library = x.library;
      break;
    }
  }
  std::map<std::string, Library> loaded;
  bool ok = true;
  for (std::size_t i = 0; i < symbols.externals.size(); ++i) {
    const ExternalSymbol& x = symbols.externals[i];
    std::string lib_name = x.library.empty() ? first_library : x.library;
    if (lib_name.empty()) {
      sink.error(x.loc, "external function '" + x.name +
                            "' names no library (write (:library \"NAME\") before it)");
      ok = false;
      continue;
    }
    auto it = loaded.find(lib_name);
    if (it == loaded.end()) {
      Library lib;
      std::vector<std::string> tried;
      lib.path = find_library(lib_name, search, tried);
      if (lib.path.empty()) {
        std::string list;
        for (const std::string& t : tried) list += (list.empty() ? "" : ", ") + t;
        sink.error(x.loc, "cannot find external library '" + lib_name + "' (tried: " + list + ")");
      } else {
        void* h = dlopen(lib.path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (h == nullptr) {
          const char* why = dlerror();
          sink.error(x.loc, "cannot load external library '" + lib.path + "': " +
                                (why != nullptr ? why : "unknown error"));
        } else {
          lib.handle = std::shared_ptr<void>(h, [](void* p) { dlclose(p); });
          using VersionFn = int (*)();
          auto version = reinterpret_cast<VersionFn>(dlsym(h, "pddl_ext_abi_version"));
          if (version != nullptr && version() != PDDL_EXT_ABI_VERSION) {
            sink.error(x.loc, "external library '" + lib.path + "' is written for ABI version " +
                                  std::to_string(version()) + ", expected " +
                                  std::to_string(PDDL_EXT_ABI_VERSION));
            lib.handle.reset();
          } else {
            task.library_handles.push_back(lib.handle);
          }
        }
      }
      it = loaded.emplace(lib_name, std::move(lib)).first;
    }
    if (!it->second.handle) {
      ok = false;
      continue;
    }
    std::string sym = external_symbol_name(x.name);
    void* f = dlsym(it->second.handle.get(), sym.c_str());
    if (f == nullptr) {
      sink.error(x.loc, "external library '" + it->second.path + "' has no symbol '" + sym +
                            "' for function '" + x.name + "'");
      ok = false;
      continue;
    }
    task.externals[i] = {x.name, x.arity, reinterpret_cast<pddl_ext_function>(f)};
    // The optional interval extension (external_abi.h).
    if (void* b = dlsym(it->second.handle.get(), (sym + "_bounds").c_str())) {
      task.externals[i].bounds = reinterpret_cast<pddl_ext_bounds_function>(b);
    }
  }
  return ok;
}

}  // namespace pddl::core
