#!/usr/bin/env bash
# scripts/code-figures over a fixture tree made here: function lengths (lambdas inside their
# function, class-inline members, braces in comments and strings), the 80/100-line counts, public
# methods and mutable members per class in both header layouts, and with --build the direct links
# of a tiny configured CMake project. Each finder (ctags when installed, the brace scan always)
# must give the same figures.
#   tests/scripts/code_figures.sh WORKDIR
set -uo pipefail
cd "$(dirname "$0")/../.."
fail() { echo "FAIL: $*" >&2; exit 1; }
w=${1:?work dir}
rm -rf "$w" && mkdir -p "$w/tree" && cd "$w/tree" || fail "cannot make $w"
repo=$OLDPWD

mkdir -p runtime/anim/include/ringside/anim runtime/include/ringside/core runtime/core tools/demo
cat >runtime/anim/include/ringside/anim/widget.hpp <<'EOF'
#pragma once
#include <array>
#include <string>
namespace ringside::anim {
// class Fake { a brace in a comment };
class Widget {
 public:
  static constexpr int kSize = 3;
  Widget() = default;
  explicit Widget(int n) : n_(n), name_{"w{"} {}
  ~Widget();
  Widget(const Widget&) = delete;
  static Widget make(int n);
  int size() const { return n_; }
  int twice() const {
    auto f = [this](int k) { return k * n_; };
    return f(2);
  }
  bool operator==(const Widget& o) const { return n_ == o.n_; }
  void reset() = delete;
  const std::string& name() const;
 protected:
  void hook();
 private:
  void helper();
  int n_ = 0;
  std::string name_;
  mutable std::array<int, kSize> cache_{}, scratch_{};
  mutable int hits_ = 0;
  struct Inner {
    int get() const { return 1; }
    mutable bool dirty = false;
  };
};
}  // namespace ringside::anim
EOF
cat >runtime/include/ringside/core/old.hpp <<'EOF'
#pragma once
namespace ringside {
struct Old {
  int a() const { return 1; }
  int b() const;
};
}  // namespace ringside
EOF
cat >runtime/core/hidden.hpp <<'EOF'
#pragma once
class Hidden {
 public:
  void x();
};
EOF
# tools/demo/long.cpp: functions of 100, 81 and 80 lines (name line to closing brace), the first
# with a lambda and braces in a raw string, a string and a character literal.
body() {  # NAME LINES
  echo "int $1(int x) {"
  echo "  auto add = [&](int k) {"
  echo "    x += k;"
  echo "  };"
  echo '  const char* s = R"({ }} {)"; const char* t = "}"; char c = '"'}'"';'
  for _ in $(seq 1 $(($2 - 7))); do echo "  add(1);"; done
  echo "  return x + s[0] + t[0] + c;"
  echo "}"
}
{
  echo "namespace {"
  echo "int short_one() { return 1; }"
  echo "}  // namespace"
  body hundred 100
  body eighty_one 81
  body eighty 80
} >tools/demo/long.cpp
hundred_line=$(grep -n "^int hundred(" tools/demo/long.cpp | cut -d: -f1)
long_lines=$(wc -l <tools/demo/long.cpp)

# A tiny CMake project for --build: app -> b (private), b -> a (public) and m (private).
mkdir -p cmake_project
cat >cmake_project/CMakeLists.txt <<'EOF'
cmake_minimum_required(VERSION 3.20)
project(fixture CXX)
add_library(a STATIC a.cpp)
add_library(fixture::a ALIAS a)
add_library(b STATIC b.cpp)
target_link_libraries(b PUBLIC fixture::a PRIVATE m)
add_executable(app app.cpp)
target_link_libraries(app PRIVATE b)
EOF
echo "int a() { return 1; }" >cmake_project/a.cpp
echo "int b() { return 2; }" >cmake_project/b.cpp
echo "int main() {}" >cmake_project/app.cpp
cmake -S cmake_project -B "$w/build" >"$w/configure.log" 2>&1 || fail "the fixture project does not configure (see $w/configure.log)"

check() {  # JSON FINDER: the figures every finder must give
  python3 - "$1" "$2" "$hundred_line" "$long_lines" <<'EOF' || exit 1
import json, sys
fig, finder, hundred_line, long_lines = json.load(open(sys.argv[1])), sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
problems = []
def expect(what, got, want):
    if got != want:
        problems.append(f"{what}: got {got!r}, want {want!r}")
expect("finder", fig["finder"].startswith("Universal Ctags") if finder == "ctags" else "brace-matching scan" in fig["finder"], True)
expect("largest file", fig["files"]["largest"][0], {"file": "tools/demo/long.cpp", "lines": long_lines})
funcs = fig["functions"]
top = funcs["largest"][0]
expect("largest function", (top["file"], top["line"], top["name"], top["lines"]),
       ("tools/demo/long.cpp", hundred_line, "hundred", 100))
expect("counts over 80 / of 100 or more / over 100",
       (funcs["count_over_80"], funcs["count_100_or_more"], funcs["count_over_100"]), (2, 1, 0))
expect("functions over 80", [f["name"] for f in funcs["over_80"]], ["hundred", "eighty_one"])
by_name = {f["qualified"]: f for f in funcs["all"]}
expect("Widget::twice (its lambda inside)", by_name.get("Widget::twice", {}).get("lines"), 4)
expect("short_one", by_name.get("short_one", {}).get("lines"), 1)
expect("lambdas are no functions", [f for f in funcs["all"] if f["name"].startswith("__anon")], [])
expect("function count", funcs["count"], 10)
classes = {c["class"]: c for c in fig["classes"]}
expect("classes", sorted(classes), ["ringside::Old", "ringside::anim::Widget", "ringside::anim::Widget::Inner"])
widget = classes.get("ringside::anim::Widget", {})
expect("Widget file", widget.get("file"), "runtime/anim/include/ringside/anim/widget.hpp")
expect("Widget public methods", sorted(widget.get("public", [])), ["make", "name", "operator ==", "size", "twice"])
expect("Widget static", widget.get("static"), 1)
expect("Widget mutable", sorted(widget.get("mutable", [])), ["cache_", "hits_", "scratch_"])
expect("Widget other methods", widget.get("other_methods"), 2)
inner = classes.get("ringside::anim::Widget::Inner", {})
expect("Inner", (inner.get("public_methods"), inner.get("mutable_members")), (1, 1))
expect("Old (the old layout)", classes.get("ringside::Old", {}).get("public_methods"), 2)
targets = {t["target"]: t for t in fig.get("targets", [])}
expect("targets", sorted(targets), ["a", "app", "b"])
expect("app links", targets.get("app", {}).get("links"), [{"name": "b", "visibility": "private"}])
expect("b links", sorted((l["name"], l["visibility"]) for l in targets.get("b", {}).get("links", [])),
       [("a", "public"), ("m", "private")])
expect("a links", targets.get("a", {}).get("links"), [])
expect("types", [targets[t]["type"] for t in sorted(targets)], ["STATIC_LIBRARY", "EXECUTABLE", "STATIC_LIBRARY"])
if problems:
    print(f"FAIL ({finder}):\n  " + "\n  ".join(problems), file=sys.stderr)
    sys.exit(1)
EOF
}

finders=scan
command -v ctags >/dev/null && finders="ctags scan" || echo "note: ctags is not installed; only the scan is checked"
for finder in $finders; do
  "$repo/scripts/code-figures" --json --finder "$finder" --build "$w/build" "$w/tree" >"$w/$finder.json" \
    || fail "code-figures --finder $finder exited $?"
  check "$w/$finder.json" "$finder"
done
[ -e "$w/build/.cmake/api/v1/query/codemodel-v2" ] || fail "no File API query was written"

# The text form names the largest function with file:line and the links per target.
text=$("$repo/scripts/code-figures" --build "$w/build" "$w/tree") || fail "code-figures (text) exited $?"
echo "$text"
grep -Eq "^ +100  tools/demo/long.cpp:$hundred_line  hundred$" <<<"$text" || fail "the text does not list hundred"
grep -Eq "^  app \[executable\]: b \(private\)$" <<<"$text" || fail "the text does not give app's links"
grep -Eq "^  b \[static_library\]: a, m \(private\)$" <<<"$text" || fail "the text does not give b's links"
"$repo/scripts/code-figures" --help | grep -q "universal-ctags" || fail "--help does not say how functions are found"
echo ok
