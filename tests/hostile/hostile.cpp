// The hostile corpus: inputs an attacker or a careless user would feed the CLI, generated here from
// the project's small seeds (nothing large is committed), one case per class of failure and per
// limit (docs/reliability.md). Each case runs `ringside` in a fresh folder under a memory limit and
// a timeout, and checks what the user is promised:
//   - the exit code (1 bad input, 2 usage; 0 where the input is fine and must keep working),
//   - every error line has the shape `path[:line[:col]]: error: ...` (or `ringside CMD: error:`),
//     and the first names the expected file; nothing else on stderr looks like a crash,
//   - no output and no temporary file appears, and an existing output is byte-for-byte unchanged.
// Usage: ringside_hostile --ringside PATH --source DIR --work DIR [--class NAME] [--list] [--no-limits]
//                         [--time-scale X]   (time bounds times X: sanitized builds are slower)
//        ringside_hostile ... --kill pack|sim [--moments N]     (kill tests)
//        ringside_hostile ... --soak BOUTS                      (soak: learning bouts in one process)
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

std::string g_ringside, g_source;
bool g_limits = true;
double g_time_scale = 1;  // sanitized builds run several times slower

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}
void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f << bytes;
}

// A GLB split into its JSON and its binary chunk, and put back together.
struct Glb {
  json doc;
  std::string bin;
  static Glb read(const fs::path& p) {
    const std::string b = slurp(p);
    Glb g;
    std::uint32_t jlen;
    std::memcpy(&jlen, b.data() + 12, 4);
    g.doc = json::parse(b.substr(20, jlen));
    if (b.size() > 20 + jlen + 8) {
      std::uint32_t blen;
      std::memcpy(&blen, b.data() + 20 + jlen, 4);
      g.bin = b.substr(28 + jlen, blen);
    }
    return g;
  }
  // `text` replaces the JSON chunk verbatim when given (for JSON no serializer would write).
  std::string bytes(const std::string* text = nullptr) const {
    std::string j = text ? *text : doc.dump();
    while (j.size() % 4) j += ' ';
    std::string b = bin;
    while (b.size() % 4) b += '\0';
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::uint32_t total = 12 + 8 + j.size() + (b.empty() ? 0 : 8 + b.size());
    std::string out = "glTF" + u32(2) + u32(total) + u32(j.size()) + "JSON" + j;
    if (!b.empty()) out += u32(b.size()) + "BIN" + std::string(1, '\0') + b;
    return out;
  }
};

// One hostile input: files made in `dir`, the command, and what must happen.
struct Case {
  std::string cls, name;
  std::function<std::vector<std::string>(const fs::path& dir)> make;  // returns the arguments
  int exit_code = 1;
  std::string error_file;   // the first error line must start with this (relative to dir); "" = any
  std::string stderr_re;    // and stderr must match this, when given
  std::string output = "out.glb";  // must not appear (exit != 0), or must appear (exit 0)
  bool existing = false;    // an output exists before the run and must be unchanged
  double seconds = 20;      // wall-clock bound
  long mib = 2048;          // address-space bound
};

struct Run {
  int code = -1;
  bool timed_out = false;
  std::string err, out;
  double seconds = 0;
};

Run run(const fs::path& dir, const std::vector<std::string>& args, double seconds, long mib) {
  Run r;
  const fs::path out = dir / ".stdout", err = dir / ".stderr";
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    const int in = open("/dev/null", O_RDONLY);
    dup2(in, 0);
    if (g_limits && mib > 0) {  // mib 0: no memory limit
      rlimit as{static_cast<rlim_t>(mib) << 20, static_cast<rlim_t>(mib) << 20};
      setrlimit(RLIMIT_AS, &as);
    }
    rlimit core{0, 0};
    setrlimit(RLIMIT_CORE, &core);
    // A bout that renders opens GL: under ASan it runs without leak detection, as the GL test cases
    // do (tests/CMakeLists.txt: Mesa's driver allocations show as leaks of an unknown module).
    if (!args.empty() && args[0] == "bout") {
      const char* asan = std::getenv("ASAN_OPTIONS");
      const std::string options = std::string(asan ? asan : "") + ":detect_leaks=0";
      setenv("ASAN_OPTIONS", options.c_str(), 1);
    }
    std::vector<char*> argv{const_cast<char*>(g_ringside.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(g_ringside.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (t > seconds) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    usleep(5000);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// ---- seeds -----------------------------------------------------------------------------------
std::string src(const std::string& rel) { return g_source + "/" + rel; }
std::string good_bvh() { return slurp(src("tests/data/bvh/good.bvh")); }
std::string mini_bvh() { return slurp(src("tests/data/bout/mini_take.bvh")); }
// `ringside sim` with the project's two profiles, then `extra`.
std::vector<std::string> sim(std::vector<std::string> extra) {
  std::vector<std::string> a{"sim", "--red", src("annotations/profiles/boxer.xml"), "--blue",
                             src("annotations/profiles/puncher.xml")};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// The take glb, ingested once from the good BVH by the ringside under test.
fs::path g_take_glb, g_human_glb;  // and the mini take (a whole figure), for plots
Glb take() { return Glb::read(g_take_glb); }
Glb bout() { return Glb::read(src("tests/data/bout/mini_bout.glb")); }

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
  return s;
}

// A BVH hierarchy of `n` joints as siblings under the root (or a chain when `chain`), each with an
// end site, and one motion frame.
// An ASF skeleton: a root with `n` bones, all on the root (flat) or each on the last (a chain).
std::string wide_asf(int n, bool chain) {
  std::string s = ":version 1.10\n:units\n  length 1\n  angle deg\n:root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n"
                  "  position 0 0 0\n  orientation 0 0 0\n:bonedata\n";
  for (int i = 0; i < n; ++i)
    s += "  begin\n    name b" + std::to_string(i) + "\n    direction " + (chain ? "1 0 0" : "0 1 0") +
         "\n    length 1\n    axis 0 0 0 XYZ\n    dof rx\n  end\n";
  s += ":hierarchy\n  begin\n";
  if (chain) {
    s += "    root b0\n";
    for (int i = 1; i < n; ++i) s += "    b" + std::to_string(i - 1) + " b" + std::to_string(i) + "\n";
  } else {
    s += "    root";
    for (int i = 0; i < n; ++i) s += " b" + std::to_string(i);
    s += "\n";
  }
  return s + "  end\n";
}
// AMC frames for wide_asf(n): every bone's one value.
std::string wide_amc(int n, int frames) {
  std::string s = ":FULLY-SPECIFIED\n:DEGREES\n";
  for (int f = 1; f <= frames; ++f) {
    s += std::to_string(f) + "\nroot 0 0 0 0 0 0\n";
    for (int i = 0; i < n; ++i) s += "b" + std::to_string(i) + " 1\n";
  }
  return s;
}

std::string wide_bvh(int n, bool comb) {
  std::string s = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int i = 0; i < n; ++i) {
    s += "JOINT j" + std::to_string(i) + "\n{\nOFFSET " + (comb ? "1 0 0" : "0 1 0") + "\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    s += "End Site\n{\nOFFSET 0 1 0\n}\n";
    if (!comb) s += "}\n";
    else if (i + 1 < n) s += "";  // comb: the next joint nests inside this one
  }
  if (comb) for (int i = 0; i < n; ++i) s += "}\n";
  s += "}\nMOTION\nFrames: 1\nFrame Time: 0.033333\n";
  std::string line = "0 90 0 0 0 0";
  for (int i = 0; i < n; ++i) line += " 0 0 0";
  return s + line + "\n";
}

// The repertoire and manifest of the mini bout, copied into `dir` (manifest path edited by `edit`).
void copy_mini_pack(const fs::path& dir, const std::string& take_path) {
  std::string manifest = slurp(src("tests/data/bout/mini_takes.xml"));
  manifest = replace_all(manifest, "path=\"mini_take.bvh\"", "path=\"" + take_path + "\"");
  spit(dir / "mini_takes.xml", manifest);
  spit(dir / "rep.xml", slurp(src("tests/data/bout/mini_repertoire.xml")));
}

// Issue 24's classes, one file per area; each defines a function that adds its cases to `v`.
#include "cases_outputs.hpp"  // shell, links, output-is-input, two-outputs, partial, wrap, nan, root (bout, clean, ingest, ...)
#include "cases_sim.hpp"      // merge, and sim's outputs and limits
#include "cases_xml.hpp"      // slow-xml, causes, lint-load

std::vector<Case> cases() {
  std::vector<Case> v;
  auto add = [&](Case c) { v.push_back(std::move(c)); };
  const std::string shape_glb = "in.glb";

  // ---- memory-unsafe reads of glTF ------------------------------------------------------------
  for (const std::string cmd : {"inspect", "simplify"}) {
    add({"gltf-memory", cmd + "_accessor_count_2_62", [cmd](const fs::path& d) {
      Glb g = take();
      for (auto& a : g.doc["accessors"]) if (a["type"] == "VEC4") { a["count"] = 4611686018427387904ull; break; }
      spit(d / "in.glb", g.bytes());
      if (cmd == "inspect") return std::vector<std::string>{"inspect", "in.glb"};
      return std::vector<std::string>{"simplify", "in.glb", "-o", "out.glb"};
    }, 1, "in.glb"});
  }
  add({"gltf-memory", "times_accessor_count_2_62", [](const fs::path& d) {
    Glb g = take();
    const int input = g.doc["animations"][0]["samplers"][0]["input"];
    g.doc["accessors"][input]["count"] = 4611686018427387903ull;
    spit(d / "in.glb", g.bytes());
    return std::vector<std::string>{"simplify", "in.glb", "-o", "out.glb"};
  }, 1, "in.glb"});
  add({"gltf-memory", "bout_accessor_count_2_62", [](const fs::path& d) {
    Glb g = bout();
    for (auto& a : g.doc["accessors"]) a["count"] = 4611686018427387904ull;
    spit(d / "in.glb", g.bytes());
    return sim({"--assets", "in.glb", "--json", "out.json"});
  }, 1, "in.glb", "", "out.json"});
  for (const std::string cmd : {"inspect", "sim"}) {
    add({"gltf-memory", cmd + "_json_nested_100k", [cmd](const fs::path& d) {
      Glb g = cmd == "sim" ? bout() : take();
      std::string text = g.doc.dump();
      text.insert(1, "\"extras\":" + std::string(100000, '[') + std::string(100000, ']') + ",");
      spit(d / "in.glb", g.bytes(&text));
      if (cmd == "inspect") return std::vector<std::string>{"inspect", "in.glb"};
      return sim({"--assets", "in.glb", "--json", "out.json"});
    }, 1, "in.glb", "", "out.json"});
  }
  add({"gltf-memory", "draco_missing_attribute", [](const fs::path& d) {
    Glb g = bout();
    for (auto& m : g.doc["meshes"])
      for (auto& p : m["primitives"])
        if (p.contains("extensions")) p["extensions"]["KHR_draco_mesh_compression"]["attributes"]["NOPE"] = 99;
    spit(d / "in.glb", g.bytes());
    return std::vector<std::string>{"inspect", "in.glb"};
  }, 1, "in.glb"});
  add({"gltf-memory", "draco_buffer_view_minus_1", [](const fs::path& d) {
    Glb g = bout();
    for (auto& m : g.doc["meshes"])
      for (auto& p : m["primitives"])
        if (p.contains("extensions")) p["extensions"]["KHR_draco_mesh_compression"]["bufferView"] = -1;
    spit(d / "in.glb", g.bytes());
    return std::vector<std::string>{"render", "in.glb", "-o", "out.png"};
  }, 1, "in.glb", "", "out.png"});
  // tinygltf checks a BIN chunk's length without its 8-byte header: 8 bytes more than the file
  // holds were read past the end.
  add({"gltf-memory", "glb_bin_chunk_8_bytes_long", [](const fs::path& d) {
    std::string b = bout().bytes();
    std::uint32_t jlen, blen;
    std::memcpy(&jlen, b.data() + 12, 4);
    std::memcpy(&blen, b.data() + 20 + jlen, 4);
    blen += 8;
    std::memcpy(b.data() + 20 + jlen, &blen, 4);
    spit(d / "in.glb", b);
    return sim({"--assets", "in.glb", "--json", "out.json"});
  }, 1, "in.glb", "second GLB chunk", "out.json"});
  add({"gltf-memory", "glb_length_not_the_file", [](const fs::path& d) {
    spit(d / "in.glb", take().bytes() + std::string(4, '\0'));
    return std::vector<std::string>{"inspect", "in.glb"};
  }, 1, "in.glb", "header says"});
  add({"gltf-memory", "extras_wrong_type", [](const fs::path& d) {
    Glb g = bout();
    g.doc["extras"]["ringside"]["frameRate"] = "fast";
    g.doc["extras"]["ringside"]["formatVersion"] = "two";
    spit(d / "in.glb", g.bytes());
    return std::vector<std::string>{"inspect", "in.glb", "--json"};
  }, 1, "in.glb"});
  add({"gltf-memory", "take_extras_wrong_type", [](const fs::path& d) {
    Glb g = take();
    g.doc["extras"] = {{"ringside", {{"motionRoot", 5}, {"units", {1, 2}}, {"frameRate", "fast"}}}};
    spit(d / "in.glb", g.bytes());
    return std::vector<std::string>{"simplify", "in.glb", "-o", "out.glb", "--json"};
  }, 1, "in.glb"});
  add({"gltf-memory", "bvh_joint_name_not_utf8", [](const fs::path& d) {
    spit(d / "in.bvh", replace_all(good_bvh(), "JOINT Spine", "JOINT Sp\xff" "ine"));
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb", "--json"};
  }, 1, "in.bvh", "not valid UTF-8"});
  add({"gltf-memory", "path_not_utf8", [](const fs::path& d) {
    spit(d / "in\xff.bvh", good_bvh());
    return std::vector<std::string>{"ingest", "in\xff.bvh", "-o", "out.glb", "--json"};
  }, 0, "", "", "out.glb"});

  // ---- files read that were never named ---------------------------------------------------------
  auto gltf_with_uri = [](const fs::path& d, const std::string& uri) {
    Glb g = take();
    spit(d / "take.bin", g.bin);
    g.doc["buffers"][0]["uri"] = uri;
    g.bin.clear();
    fs::create_directories(d / "sub");
    spit(d / "sub" / "in.gltf", g.doc.dump());
  };
  // (Loop variables are copied, not structured bindings: clang 14 cannot capture those.)
  for (const auto& item : std::vector<std::pair<std::string, std::string>>{
           {"uri_absolute", "/etc/passwd"}, {"uri_dotdot", "../take.bin"}, {"uri_device", "/dev/zero"},
           {"uri_encoded_dotdot", "%2e%2e/take.bin"}, {"uri_file_scheme", "file:///etc/passwd"}}) {
    const std::string name = item.first, uri = item.second;
    add({"uri", name, [=](const fs::path& d) {
      gltf_with_uri(d, uri);
      return std::vector<std::string>{"simplify", "sub/in.gltf", "-o", "out.glb"};
    }, 1, "sub/in.gltf", "buffer"});
  }
  add({"uri", "uri_relative_to_document", [=](const fs::path& d) {
    gltf_with_uri(d, "take.bin");
    fs::rename(d / "take.bin", d / "sub" / "take.bin");
    return std::vector<std::string>{"simplify", "sub/in.gltf", "-o", "out.glb"};
  }, 0, "", "", "out.glb"});
  add({"uri", "manifest_path_outside", [](const fs::path& d) {
    copy_mini_pack(d, "/etc/passwd");
    return std::vector<std::string>{"lint", "mini_takes.xml"};
  }, 1, "mini_takes.xml", "not a BVH", ""});
  add({"uri", "manifest_path_absolute_bvh", [](const fs::path& d) {
    copy_mini_pack(d, src("tests/data/bvh/good.bvh"));
    return std::vector<std::string>{"lint", "mini_takes.xml"};
  }, 1, "mini_takes.xml", "outside", ""});
  add({"uri", "manifest_path_dotdot_pack", [](const fs::path& d) {
    fs::create_directories(d / "a");
    spit(d / "secret.bvh", mini_bvh());
    copy_mini_pack(d / "a", "../secret.bvh");
    return std::vector<std::string>{"pack", "--repertoire", "a/rep.xml", "-o", "out.glb", "--spacing-mm", "30"};
  }, 1, "a/mini_takes.xml", "outside", "out.glb"});
  add({"uri", "manifest_path_not_bvh", [](const fs::path& d) {
    copy_mini_pack(d, "rep.xml");
    return std::vector<std::string>{"pack", "--repertoire", "rep.xml", "-o", "out.glb", "--spacing-mm", "30"};
  }, 1, "mini_takes.xml", "BVH", "out.glb"});

  // ---- outputs that destroy data ----------------------------------------------------------------
  add({"outputs", "report_fails_after_output", [](const fs::path& d) {
    spit(d / "in.glb", slurp(g_take_glb));
    fs::create_directories(d / "report.json");
    return std::vector<std::string>{"simplify", "in.glb", "-o", "out.glb", "--report", "report.json"};
  }, 2, "", "report.json", "out.glb", true});
  add({"outputs", "sim_log_fails_after_json", [](const fs::path& d) {
    fs::create_directories(d / "log");
    return sim({"--assets", src("tests/data/bout/mini_bout.glb"), "--json", "out.json", "--log", "log", "--rounds", "1"});
  }, 2, "", "log", "out.json", true});
  add({"outputs", "output_is_input", [](const fs::path& d) {
    spit(d / "out.glb", good_bvh());
    return std::vector<std::string>{"ingest", "out.glb", "-o", "out.glb"};
  }, 2, "", "same file", "out.glb", true});
  add({"outputs", "stale_temporary_removed", [](const fs::path& d) {
    spit(d / ".out.glb.999999999.tmp", "left by a killed run");  // a PID above any pid_max
    spit(d / "in.bvh", good_bvh());
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb"};
  }, 0, "", "", "out.glb"});
  add({"outputs", "name_249_characters", [](const fs::path& d) {
    spit(d / "in.bvh", good_bvh());
    return std::vector<std::string>{"ingest", "in.bvh", "-o", std::string(245, 'n') + ".glb"};
  }, 0, "", "", std::string(245, 'n') + ".glb"});

  // ---- ASF/AMC ----------------------------------------------------------------------------------
  add({"asf", "asf_1e5_bones", [](const fs::path& d) {
    spit(d / "in.asf", wide_asf(100000, false));
    spit(d / "in.amc", wide_amc(0, 1));
    return std::vector<std::string>{"ingest", "in.asf", "in.amc", "-o", "out.glb"};
  }, 1, "in.asf", "bones \\(the limit", "out.glb", false, 15, 1024});
  // A chain at the bone limit: no pass may recurse or go quadratic.
  add({"asf", "asf_chain_4000_bones_at_limit", [](const fs::path& d) {
    spit(d / "in.asf", wide_asf(4000, true));
    spit(d / "in.amc", wide_amc(4000, 3));
    return std::vector<std::string>{"ingest", "in.amc", "in.asf", "-o", "out.glb", "--units", "cm"};
  }, 0, "", "", "out.glb", false, 20, 1024});
  add({"asf", "amc_frame_number_overflow", [](const fs::path& d) {
    spit(d / "in.asf", wide_asf(2, false));
    spit(d / "in.amc", ":DEGREES\n99999999999999999999\nroot 0 0 0 0 0 0\nb0 1\nb1 1\n");
    return std::vector<std::string>{"ingest", "in.asf", "in.amc", "-o", "out.glb"};
  }, 1, "in.amc:2:1", "frame number out of range", "out.glb"});
  add({"asf", "amc_truncated_in_a_frame", [](const fs::path& d) {
    spit(d / "in.asf", wide_asf(2, false));
    std::string amc = wide_amc(2, 50);
    spit(d / "in.amc", amc.substr(0, amc.size() - 5));
    return std::vector<std::string>{"ingest", "in.asf", "in.amc", "-o", "out.glb"};
  }, 1, "in.amc:", "frame 50 does not give bone 'b1'", "out.glb"});
  add({"asf", "asf_hierarchy_cycle", [](const fs::path& d) {
    std::string asf = wide_asf(3, false);
    asf = replace_all(asf, "    root b0 b1 b2\n", "    root b0\n    b1 b2\n    b2 b1\n");
    spit(d / "in.asf", asf);
    spit(d / "in.amc", wide_amc(3, 1));
    return std::vector<std::string>{"ingest", "in.asf", "in.amc", "-o", "out.glb"};
  }, 1, "in.asf:", "placed twice|not reached from the root", "out.glb"});
  // Bones defined after the hierarchy placed the others (the reader sized its lists then).
  add({"asf", "asf_bonedata_after_hierarchy", [](const fs::path& d) {
    std::string asf = wide_asf(2, false) + ":bonedata\n  begin\n    name late\n    direction 0 1 0\n    length 1\n  end\n";
    spit(d / "in.asf", asf);
    spit(d / "in.amc", wide_amc(2, 1));
    return std::vector<std::string>{"ingest", "in.asf", "in.amc", "-o", "out.glb"};
  }, 1, "in.asf:", ":bonedata after :hierarchy", "out.glb"});
  add({"asf", "asf_without_its_amc", [](const fs::path& d) {
    spit(d / "in.asf", wide_asf(2, false));
    return std::vector<std::string>{"ingest", "in.asf", "-o", "out.glb"};
  }, 2, "", "needs its AMC motion", "out.glb"});
  add({"asf", "amc_against_another_skeleton", [](const fs::path& d) {
    spit(d / "in.asf", wide_asf(2, false));
    spit(d / "in.amc", wide_amc(3, 2));
    return std::vector<std::string>{"ingest", "in.asf", "in.amc", "-o", "out.glb"};
  }, 1, "in.amc:7:1", "unknown bone 'b2'", "out.glb"});

  // ---- unbounded time and memory ------------------------------------------------------------------
  add({"limits", "bvh_declares_1e8_frames", [](const fs::path& d) {
    std::string s = good_bvh();
    s = std::regex_replace(s, std::regex("Frames: [0-9]+"), "Frames: 100000000");
    spit(d / "in.bvh", s);
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb"};
  }, 1, "in.bvh", "", "out.glb", false, 10, 512});
  add({"limits", "bvh_1e5_sibling_joints", [](const fs::path& d) {
    spit(d / "in.bvh", wide_bvh(100000, false));
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb"};
  }, 1, "in.bvh", "joints", "out.glb", false, 15, 1024});
  add({"limits", "bvh_comb_30k_joints", [](const fs::path& d) {
    spit(d / "in.bvh", wide_bvh(30000, true));
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb"};
  }, 1, "in.bvh", "", "out.glb", false, 15, 1024});
  // Just inside the joint limit: every hierarchy pass must be linear (or close), so these finish.
  add({"limits", "bvh_4000_sibling_joints_at_limit", [](const fs::path& d) {
    spit(d / "in.bvh", wide_bvh(4000, false));
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb", "--units", "cm"};
  }, 0, "", "", "out.glb", false, 15, 1024});
  add({"limits", "bvh_comb_4000_joints_at_limit", [](const fs::path& d) {
    spit(d / "in.bvh", wide_bvh(4000, true));
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb", "--units", "cm"};
  }, 0, "", "", "out.glb", false, 15, 1024});
  add({"limits", "gltf_200k_nodes_child_first", [](const fs::path& d) {
    Glb g = take();
    json nodes = json::array();
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      json node = {{"name", "n" + std::to_string(i)}};
      if (i > 0) node["children"] = {i - 1};  // every node's child is listed before it
      nodes.push_back(node);
    }
    g.doc["nodes"] = nodes;
    g.doc["scenes"] = {{{"nodes", {n - 1}}}};
    g.doc.erase("skins");
    for (auto& a : g.doc["animations"]) for (auto& c : a["channels"]) c["target"]["node"] = 0;
    spit(d / "in.glb", g.bytes());
    return std::vector<std::string>{"simplify", "in.glb", "-o", "out.glb"};
  }, 1, "in.glb", "", "out.glb", false, 15, 1024});
  add({"limits", "gltf_1m_nodes", [](const fs::path& d) {
    Glb g = take();
    for (int i = 0; i < 1000000; ++i) g.doc["nodes"].push_back(json::object());  // after the real ones
    spit(d / "in.glb", g.bytes());
    return std::vector<std::string>{"simplify", "in.glb", "-o", "out.glb"};
  }, 1, "in.glb", "nodes", "out.glb", false, 15, 2048});
  add({"limits", "dev_zero_as_input", [](const fs::path&) {
    return std::vector<std::string>{"ingest", "/dev/zero", "-o", "out.glb"};
  }, 3, "/dev/zero", "not a regular file", "out.glb", false, 5, 512});
  add({"limits", "fifo_as_input", [](const fs::path& d) {
    mkfifo((d / "in.bvh").c_str(), 0644);
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb"};
  }, 3, "in.bvh", "not a regular file", "out.glb", false, 5, 512});
  add({"limits", "fifo_as_xml", [](const fs::path& d) {
    mkfifo((d / "in.xml").c_str(), 0644);
    return std::vector<std::string>{"lint", "in.xml"};
  }, 3, "in.xml", "not a regular file", "", false, 5, 512});
  add({"limits", "xml_100k_attributes", [](const fs::path& d) {
    std::string s = "<?xml version=\"1.0\"?>\n<profile";
    for (int i = 0; i < 100000; ++i) s += " a" + std::to_string(i) + "=\"1\"";
    spit(d / "in.xml", s + "/>\n");
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml", "", "", false, 10, 1024});
  add({"limits", "xml_too_large", [](const fs::path& d) {
    std::string s = "<?xml version=\"1.0\"?>\n<!--" + std::string(80 << 20, 'x') + "-->\n<profile/>\n";
    spit(d / "in.xml", s);
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml", "larger than", "", false, 10, 1024});

  // ---- numbers that pass but should not -----------------------------------------------------------
  auto bvh_num = [&](const std::string& name, std::function<std::string(std::string)> edit,
                     std::vector<std::string> extra = {}) {
    add({"numbers", name, [=](const fs::path& d) {
      spit(d / "in.bvh", edit(good_bvh()));
      std::vector<std::string> a{"ingest", "in.bvh", "-o", "out.glb"};
      a.insert(a.end(), extra.begin(), extra.end());
      return a;
    }, 1, "in.bvh"});
  };
  bvh_num("motion_1e308", [](std::string s) {
    const size_t m = s.find("Frame Time");
    const size_t line = s.find('\n', m) + 1;
    return s.substr(0, line) + "1e308 " + s.substr(line + s.substr(line).find(' ') + 1);
  });
  bvh_num("offset_1e39", [](std::string s) { return replace_all(s, "OFFSET 0 30 0", "OFFSET 0 1e39 0"); },
          {"--units", "cm"});
  bvh_num("frame_time_1e300", [](std::string s) {
    return std::regex_replace(s, std::regex("Frame Time: [0-9.]+"), "Frame Time: 1e300");
  });
  bvh_num("frame_time_1e-300", [](std::string s) {
    return std::regex_replace(s, std::regex("Frame Time: [0-9.]+"), "Frame Time: 1e-300");
  });
  add({"numbers", "units_1e300", [](const fs::path& d) {
    spit(d / "in.bvh", good_bvh());
    return std::vector<std::string>{"ingest", "in.bvh", "-o", "out.glb", "--units", "1e300"};
  }, 2, "", "--units"});
  auto opt_num = [&](const std::string& name, std::vector<std::string> args, const std::string& re) {
    add({"numbers", name, [=](const fs::path& d) {
      spit(d / "in.glb", slurp(g_human_glb));
      std::vector<std::string> a = args;
      for (auto& x : a) if (x == "BOUT") x = src("tests/data/bout/mini_bout.glb");
      return a;
    }, 2, "", re, "out.png"});
  };
  opt_num("render_time_nan", {"render", "BOUT", "--time", "nan", "-o", "out.png"}, "--time");
  opt_num("sheet_from_nan", {"sheet", "in.glb", "--from", "nan", "-o", "out.png"}, "--from");
  opt_num("plot_to_1e9", {"plot", "in.glb", "--to", "1e9", "-o", "out.png"}, "--to");
  opt_num("plot_from_after_to", {"plot", "in.glb", "--from", "10", "--to", "5", "-o", "out.png"}, "--from");
  opt_num("simplify_virtual_point_nan", {"simplify", "in.glb", "--virtual-point-mm", "nan", "-o", "out.png"},
          "--virtual-point-mm");
  opt_num("pack_spacing_nan", {"pack", "--repertoire", "r.xml", "--spacing-mm", "nan", "-o", "out.png"},
          "--spacing-mm");
  opt_num("sim_ring_inf", sim({"--assets", "BOUT", "--ring-m", "inf", "--json", "out.png"}), "--ring-m");
  for (const auto& item : std::vector<std::pair<std::string, std::string>>{
           {"ply", "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"},
           {"off", "OFF\n2000000000 2000000000 0\n0 0 0\n"},
           {"obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2000000000\n"}}) {
    const std::string ext = item.first, text = item.second;
    add({"numbers", "mesh_" + ext + "_2e9_vertices", [=](const fs::path& d) {
      spit(d / ("in." + ext), text);
      spit(d / "mini_take.bvh", mini_bvh());
      copy_mini_pack(d, "mini_take.bvh");
      return std::vector<std::string>{"pack", "--repertoire", "rep.xml", "--mesh", "in." + ext, "-o", "out.glb"};
    }, 1, "in." + ext, "", "out.glb", false, 30, 1536});
  }

  // Found by fuzzing mesh import: OpenMesh hangs, crashes or allocates without bound on these.
  for (const auto& item : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"ply_header_unclosed", "ply", "ply\nformat ascii 1.0\nelement veat\xa0x 3\nproperty float y\n"},
           {"ply_property_before_element", "ply", "ply\nformat ascii 1x 4\nproperty float x\nelement face 1\nend_header\n3 0 1 2\n"},
           {"off_negative_face_count", "off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-981473 0 2 1\n"},
           {"off_garbled_index", "off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 3 2-513158\n"},
           {"off_comment_then_garbage", "off", "OFF\n# 4 6\n0 0 0\n0 0 \xdf\xff\xff" "0 solid3\n"},
           {"off_indented_comment", "off", "OFF\n         #02OFF\n\n1 0 0\n0 1 0\n04ol410\n0"},
           {"off_letter_in_a_number", "off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2x\n"},
           {"off_nul_bytes", "off", std::string("OFF\n4 4 63 1 2 3\n0 0 0\0\0\0\0\n1 0 0\n0 1 0\n0", 40) + std::string(120, '9') + " 0 1\n3 0 2 1\n"},
           {"ply_fractional_count", "ply", "ply\nformat ascii 1.0\nelement vercii 2.0\nend_header\n0 0 0\n"},
           {"ply_upper_case_magic", "ply", "PLY\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"},
           // (libFuzzer: OpenMesh reads numbers, not lines; a 4-number vertex line shifts the rest)
           {"off_shifted_numbers", "off", "OFF\n4 2 6\n0 0 00 0\n1 0 0\n20000000001\n3 0 2 1\n3 0 1 3\n3 0 3 2 6000000000112  0 0\n"}}) {
    const std::string name = std::get<0>(item), ext = std::get<1>(item), text = std::get<2>(item);
    add({"limits", "mesh_" + name, [=](const fs::path& d) {
      spit(d / ("in." + ext), text);
      spit(d / "mini_take.bvh", mini_bvh());
      copy_mini_pack(d, "mini_take.bvh");
      return std::vector<std::string>{"pack", "--repertoire", "rep.xml", "--mesh", "in." + ext, "-o", "out.glb"};
    }, 1, "in." + ext, "", "out.glb", false, 30, 1536});
  }

  // ---- diagnostics --------------------------------------------------------------------------------
  add({"diagnostics", "output_empty", [](const fs::path& d) {
    spit(d / "in.bvh", good_bvh());
    return std::vector<std::string>{"ingest", "in.bvh", "-o", ""};
  }, 2, "", "ringside ingest: error: .*output", ""});
  add({"diagnostics", "bvh_garbage_escaped", [](const fs::path& d) {
    spit(d / "in.bvh", std::string("HIERARCHY\nROOT Hips\n{\n  \x1b[31mOFFSET\x01 0 0 0\n"));
    return std::vector<std::string>{"inspect", "in.bvh"};
  }, 1, "in.bvh", "\\\\x1b|\\\\u001b|\\\\033"});
  add({"diagnostics", "ply_bad_no_openmesh_noise", [](const fs::path& d) {
    spit(d / "in.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\nfoo bar\n");
    spit(d / "mini_take.bvh", mini_bvh());
    copy_mini_pack(d, "mini_take.bvh");
    return std::vector<std::string>{"pack", "--repertoire", "rep.xml", "--mesh", "in.ply", "-o", "out.glb"};
  }, 1, "in.ply", "", "out.glb", false, 30, 1536});
  add({"diagnostics", "gltf_json_syntax_line_col", [](const fs::path& d) {
    spit(d / "in.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [ {,} ]\n}\n");
    return std::vector<std::string>{"inspect", "in.gltf"};
  }, 1, "in.gltf:3:", ""});
  add({"diagnostics", "lint_column", [](const fs::path& d) {
    spit(d / "in.xml", "<?xml version=\"1.0\"?>\n<profile>\n  <bogus/>\n</profile>\n");
    return std::vector<std::string>{"lint", "in.xml"};
  }, 1, "in.xml:2:1:", "in.xml:3:3: error: .*'bogus'", ""});
  outputs_cases(v);
  sim_cases(v);
  xml_cases(v);
  return v;
}

bool check(const Case& c, const fs::path& dir, const std::vector<std::string>& args, std::string& why) {
  std::string before;
  const fs::path out = c.output.empty() ? fs::path() : dir / c.output;
  if (c.existing && !c.output.empty()) {
    if (!fs::exists(out)) spit(out, "an existing output that must survive\n");
    if (fs::is_regular_file(out)) before = slurp(out);
  }
  const Run r = run(dir, args, c.seconds * g_time_scale, c.mib);
  std::ostringstream w;
  if (r.timed_out) w << "ran past " << c.seconds * g_time_scale << " s; ";
  if (r.code != c.exit_code) w << "exit " << r.code << ", expected " << c.exit_code << "; ";
  static const std::regex crash("AddressSanitizer|runtime error:|terminate called|Segmentation|Aborted|bad_alloc|what\\(\\)");
  if (std::regex_search(r.err, crash)) w << "stderr shows a crash; ";
  // Every error line has the documented shape, and the first names the input.
  std::istringstream lines(r.err);
  std::string line, first;
  static const std::regex shape("^(ringside [a-z]+|[^ ].*?(:[0-9]+(:[0-9]+)?)?): error: .+");
  while (std::getline(lines, line)) {
    if (line.find("error:") == std::string::npos && line.find("terminate") == std::string::npos) continue;
    if (line.rfind("Run with --help", 0) == 0) continue;
    if (!std::regex_match(line, shape)) w << "error line has not the shape path[:line[:col]]: error: (" << line.substr(0, 200) << "); ";
    else if (first.empty()) first = line;
  }
  if (c.exit_code != 0 && first.empty()) w << "no error line; ";
  if (!c.error_file.empty() && first.rfind(c.error_file, 0) != 0)
    w << "first error does not name " << c.error_file << "; ";
  if (!c.stderr_re.empty() && !std::regex_search(r.err, std::regex(c.stderr_re)))
    w << "stderr does not match /" << c.stderr_re << "/; ";
  if (!c.output.empty()) {
    if (c.existing) {
      if (!fs::is_regular_file(out) && !fs::is_directory(out)) w << "the existing output is gone; ";
      else if (fs::is_regular_file(out) && slurp(out) != before) w << "the existing output changed; ";
    } else if (c.exit_code != 0 && fs::exists(out)) {
      w << "output " << c.output << " written by a failed run; ";
    } else if (c.exit_code == 0 && !fs::exists(out)) {
      w << "output " << c.output << " missing; ";
    }
  }
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.size() > 4 && n.rfind('.', 0) == 0 && n.substr(n.size() - 4) == ".tmp") w << "temporary " << n << " left; ";
  }
  why = w.str();
  if (!why.empty()) why += "\n    stderr: " + r.err.substr(0, 600);
  char t[64];
  std::snprintf(t, sizeof t, "%.2f s", r.seconds);
  if (why.empty()) why = t;
  return w.str().empty();
}

// Kill tests (docs/reliability.md): `cmd` is run to completion once (the reference output and its
// duration), then killed with SIGKILL at `moments` points spread over that duration and once right
// after its temporary appears. After each kill the output is the old file or the complete new one,
// never anything else; once the next run has started, no temporary is left.
int kill_test(const std::string& what, const fs::path& work, int moments) {
  const fs::path dir = work / ("kill." + what);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = what == "pack" ? "out.glb" : "out.json";
  std::vector<std::string> args;
  if (what == "pack") {
    spit(dir / "mini_take.bvh", mini_bvh());
    copy_mini_pack(dir, "mini_take.bvh");
    args = {"pack", "--repertoire", "rep.xml", "--spacing-mm", "14", "-q", "-o", out};
  } else {
    args = sim({"--assets", src("tests/data/bout/mini_bout.glb"), "--bouts", "40", "--rounds", "1", "-q", "--json", out});
  }
  auto launch = [&]() {
    pid_t pid = fork();
    if (pid == 0) {
      if (chdir(dir.c_str()) != 0) _exit(127);
      const int null = open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      std::vector<char*> argv{const_cast<char*>(g_ringside.c_str())};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(g_ringside.c_str(), argv.data());
      _exit(127);
    }
    return pid;
  };
  auto temporaries = [&]() {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      n += name.rfind("." + out + ".", 0) == 0 && name.size() > 4 && name.substr(name.size() - 4) == ".tmp";
    }
    return n;
  };
  // The reference: a full run.
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  waitpid(launch(), &status, 0);
  const double full = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cout << "FAIL kill." << what << ": the reference run failed\n";
    return 1;
  }
  const std::string complete = slurp(dir / out);
  const std::string old = "the old output, which a killed run must leave intact\n";
  int failed = 0, kills = 0, with_temporary = 0;
  for (int k = 0; k <= moments; ++k) {
    spit(dir / out, old);
    const pid_t pid = launch();
    if (k < moments) {
      usleep(static_cast<useconds_t>(1e6 * full * (k + 0.5) / moments));
    } else {  // right after the temporary appears
      for (int spin = 0; spin < 200000 && temporaries() == 0; ++spin) usleep(50);
    }
    const bool had_temporary = temporaries() > 0;
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    ++kills;
    with_temporary += had_temporary || temporaries() > 0;
    const std::string now = slurp(dir / out);
    if (now != old && now != complete) {
      std::cout << "FAIL kill." << what << " at moment " << k << ": the output is neither the old file nor the complete new one\n";
      ++failed;
    }
    // The next run: once it has started, no temporary of the killed one is left.
    const pid_t next = launch();
    bool clean = false;
    for (int spin = 0; spin < 4000 && !clean; ++spin) {
      usleep(1000);
      clean = temporaries() == 0;
    }
    kill(next, SIGKILL);
    waitpid(next, &status, 0);
    if (!clean) {
      std::cout << "FAIL kill." << what << " at moment " << k << ": the killed run's temporary is still there\n";
      ++failed;
    }
    for (const auto& e : fs::directory_iterator(dir))  // the second kill's own leftovers
      if (e.path().extension() == ".tmp") fs::remove(e.path());
  }
  std::cout << (failed ? "FAIL " : "ok   ") << "kill." << what << ": " << kills << " kills over a " << full
            << " s run (" << with_temporary << " with a temporary on disk), old output intact or complete each time\n";
  return failed ? 1 : 0;
}

// The soak (docs/reliability.md): `bouts` learning bouts in one process; every adjustment finite
// and inside the profiles' learning bounds, every number in the JSON finite, and resident memory
// growing no faster than the per-bout results sim keeps for its JSON.
int soak(const fs::path& work, int bouts) {
  const fs::path dir = work / "soak";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Run r = run(dir, sim({"--assets", src("tests/data/bout/mini_bout.glb"), "--bouts", std::to_string(bouts), "--rounds", "1",
                             "--learn", "--json", "soak.json"}),
                    3600, 0);  // memory is what this test measures: no limit
  std::cout << r.out;
  if (r.code != 0) {
    std::cout << "FAIL soak: exit " << r.code << "\n" << r.err;
    return 1;
  }
  const json j = json::parse(slurp(dir / "soak.json"), nullptr, false);
  int failed = 0;
  if (j.is_discarded()) { std::cout << "FAIL soak: soak.json is not JSON\n"; return 1; }
  std::function<void(const json&)> finite = [&](const json& v) {
    if (v.is_null()) ++failed;
    if (v.is_number_float() && !std::isfinite(v.get<double>())) ++failed;
    if (v.is_structured()) for (const auto& x : v) finite(x);
  };
  finite(j);
  if (failed) std::cout << "FAIL soak: " << failed << " null or non-finite numbers in soak.json\n";
  double lo = 1e9, hi = -1e9;
  for (const auto& b : j["perBout"])
    for (const char* c : {"red", "blue"})
      for (const auto& [k, v] : b[c]["adjustments"].items()) {
        lo = std::min(lo, v.get<double>());
        hi = std::max(hi, v.get<double>());
      }
  if (!(lo >= 0.1 - 1e-9 && hi <= 10 + 1e-9)) {  // the profiles' (and the runtime's default) learning bounds
    std::cout << "FAIL soak: adjustments range " << lo << " .. " << hi << ", outside the bounds 0.1 .. 10\n";
    ++failed;
  }
  // Memory: sim keeps every bout's results for the JSON it writes at the end (about 11 KiB per bout
  // in nlohmann's DOM), so resident memory grows with the bouts by design; what must not happen is
  // growth beyond that (a leak in the engine). The growth per bout is measured between the 10% and
  // the 100% marks and bounded at 16 KiB (docs/reliability.md, "Soak").
  std::smatch m;
  const std::regex mem("resident ([0-9.]+) MiB after ([0-9]+) bouts, ([0-9.]+) MiB after [0-9]+ bouts, ([0-9.]+) MiB after ([0-9]+) bouts");
  double per_bout_kib = -1;
  if (!std::regex_search(r.out, m, mem)) {
    std::cout << "FAIL soak: no memory line in the summary\n";
    ++failed;
  } else if (g_limits) {  // (under ASan, its quarantine of freed memory makes resident memory meaningless)
    const double n = std::stod(m[5]) - std::stod(m[2]);
    per_bout_kib = n > 0 ? (std::stod(m[4]) - std::stod(m[1])) * 1024 / n : 0;
    if (per_bout_kib > 16) {
      std::cout << "FAIL soak: resident memory grew " << per_bout_kib << " KiB per bout (from " << m[1] << " to " << m[4] << " MiB)\n";
      ++failed;
    }
  }
  std::cout << (failed ? "FAIL " : "ok   ") << "soak: " << bouts << " learning bouts, adjustments " << lo << " .. " << hi
            << ", resident memory +" << per_bout_kib << " KiB per bout, " << r.seconds << " s\n";
  return failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string only, work, kill_what;
  bool list = false;
  int soak_bouts = 0, moments = 12;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--ringside") g_ringside = fs::absolute(next());
    else if (a == "--source") g_source = fs::absolute(next());
    else if (a == "--work") work = fs::absolute(next());
    else if (a == "--class") only = next();
    else if (a == "--list") list = true;
    else if (a == "--no-limits") g_limits = false;
    else if (a == "--time-scale") g_time_scale = std::atof(next().c_str());
    else if (a == "--kill") kill_what = next();
    else if (a == "--moments") moments = std::atoi(next().c_str());
    else if (a == "--soak") soak_bouts = std::atoi(next().c_str());
    else { std::cerr << "ringside_hostile: error: unknown argument " << a << "\n"; return 2; }
  }
  const auto all = cases();
  if (list) {
    std::map<std::string, int> n;
    for (const auto& c : all) n[c.cls]++;
    for (const auto& [k, m] : n) std::cout << k << " " << m << "\n";
    std::cout << "total " << all.size() << "\n";
    return 0;
  }
  if (g_ringside.empty() || g_source.empty() || work.empty()) {
    std::cerr << "usage: ringside_hostile --ringside PATH --source DIR --work DIR [--class NAME] [--list] [--no-limits]\n";
    return 2;
  }
  fs::create_directories(work);
  if (!kill_what.empty()) return kill_test(kill_what, work, moments);
  if (soak_bouts > 0) return soak(work, soak_bouts);
  fs::remove_all(work);
  fs::create_directories(work);
  g_take_glb = fs::path(work) / "seed_take.glb";
  const Run seed = run(work, {"ingest", src("tests/data/bvh/good.bvh"), "-o", g_take_glb.string(), "-q"}, 60, 4096);
  g_human_glb = fs::path(work) / "seed_human.glb";
  const Run human = run(work, {"ingest", src("tests/data/bout/mini_take.bvh"), "-o", g_human_glb.string(), "-q"}, 60, 4096);
  if (seed.code != 0 || human.code != 0) {
    std::cerr << "ringside_hostile: error: cannot ingest the seeds: " << seed.err << human.err;
    return 1;
  }
  int failed = 0, ran = 0;
  for (const auto& c : all) {
    if (!only.empty() && c.cls != only) continue;
    const fs::path dir = fs::path(work) / (c.cls + "." + c.name);
    fs::create_directories(dir);
    const auto args = c.make(dir);
    std::string why;
    const bool ok = check(c, dir, args, why);
    ++ran;
    if (!ok) ++failed;
    std::cout << (ok ? "ok   " : "FAIL ") << c.cls << "." << c.name << ": " << why << "\n";
  }
  if (ran == 0) {  // a class that names no case would pass without testing anything
    std::cerr << "ringside_hostile: error: no case in class '" << only << "' (--list shows them)\n";
    return 1;
  }
  std::cout << ran - failed << " of " << ran << " hostile cases hold\n";
  return failed ? 1 : 0;
}
