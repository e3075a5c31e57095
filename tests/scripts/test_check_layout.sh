#!/usr/bin/env bash
# scripts/check-layout on a small tree of its own: clean, it passes; then each kind of violation
# is added alone and the check must fail naming the file (and pass again once it is removed),
# while look-alikes that break no rule (600 lines, node_modules, build and fuzz data, includes a
# layer may make, a missing catalog/) must pass. Run in a git checkout and in a plain folder,
# the check's two ways of listing files.
set -euo pipefail

check="$(cd "$(dirname "$0")/../.." && pwd)/scripts/check-layout"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
failures="$scratch/failures"  # a file, not a variable: a subshell's failures count too
: >"$failures"
section=$'\xc2\xa7'  # the section sign, spelt out so that this file cites nothing

lines() { for ((i = 1; i <= $1; i++)); do echo "int line_$i;"; done; }

write() {  # write PATH: stdin into the tree (and git's index, in the git tree)
  mkdir -p "$(dirname "$tree/$1")"
  cat >"$tree/$1"
  if [ -d "$tree/.git" ]; then git -C "$tree" add -f "$1"; fi
}

remove() {
  if [ -d "$tree/.git" ]; then git -C "$tree" rm -q -f "$1"; else rm -f "$tree/$1"; fi
}

expect_pass() {  # expect_pass RULE WHY
  local out
  if ! out=$(bash "$check" --root "$tree" "$1" 2>&1); then
    echo "FAIL ($mode): $1 should pass: $2"$'\n'"$out" | tee -a "$failures"
  fi
}

expect_fail() {  # expect_fail RULE NAMED WHY: the rule fails and its output names NAMED
  local out status=0
  out=$(bash "$check" --root "$tree" "$1" 2>&1) || status=$?
  if [ "$status" -ne 1 ] || ! grep -qF -- "$2" <<<"$out"; then
    echo "FAIL ($mode): $1 should fail (status $status) naming $2: $3"$'\n'"$out" | tee -a "$failures"
  fi
}

# violation RULE PATH WHY < content: fails with PATH named; PATH is removed again (each section
# ends by checking that its rule passes once all are gone).
violation() {
  write "$2"
  expect_fail "$1" "$2" "$3"
  remove "$2"
}

clean_tree() {
  write core/mesh/mesh.h <<<'#pragma once
#include <vector>
#include "core/base/result.h"'
  write core/base/result.h <<<'#pragma once'
  write storage/model_index.cpp <<<'#include <sqlite3.h>
#include "core/mesh/mesh.h"'
  write api/routes.cpp <<<'#include <httplib.h>
#include <nlohmann/json.hpp>
#include "storage/model_index.h"'
  write tests/core/mesh/test_mesh.cpp <<<'#include "core/mesh/mesh.h"'
  write tests/storage/test_model_index.cpp <<<'#include <sqlite3.h>'
  write core/mesh/mesh.cpp <<<"$(lines 600)"
  write scripts/tool <<<"$(lines 600)"
  write README.md <<<"Cleaning (DESIGN $section 2.1) in prose is fine."
}

run_cases() {
  clean_tree
  expect_pass lengths "a clean tree (files of exactly 600 lines)"
  expect_pass includes "a clean tree without catalog/"
  expect_pass citations "a clean tree (README is prose)"
  expect_pass mirror "a clean tree"
  bash "$check" --root "$tree" >/dev/null || echo "FAIL ($mode): all rules on a clean tree" | tee -a "$failures"

  # (a) lengths
  violation lengths core/mesh/long_mesh.cpp "a C++ file of 601 lines" <<<"$(lines 601)"
  violation lengths web/src/long_view.mjs "a JavaScript module of 601 lines" <<<"$(lines 601)"
  violation lengths scripts/long-tool "a script without an extension" <<<"$(lines 601)"
  violation lengths fuzz/make-things "an executable script elsewhere" <<<"$(echo '#!/usr/bin/env python3'; lines 600)"
  violation lengths CMakeLists.txt "a CMake file" <<<"$(lines 601)"
  write web/node_modules/dep/index.js <<<"$(lines 601)"
  write build/generated.cpp <<<"$(lines 601)"
  write fuzz/corpus/fuzz_off_reader/seed <<<"$(echo "#!"; lines 601)"  # looks like a script
  write api/openapi.yaml <<<"$(lines 601)"
  expect_pass lengths "node_modules, build/, the fuzz corpus and data files are not source"

  # (b) includes
  violation includes core/mesh/uses_storage.cpp "core including storage/" <<<'#include "storage/model_index.h"'
  violation includes core/mesh/uses_api.h "core including api/" <<<'#include "api/routes.h"'
  violation includes core/mesh/uses_server.cpp "core including server/" <<<'  #  include "server/serve_command.h"'
  violation includes core/mesh/uses_catalog.cpp "core including catalog/" <<<'#include "catalog/catalog.h"'
  violation includes core/mesh/uses_http.cpp "core including httplib" <<<'#include <httplib.h>'
  violation includes core/mesh/uses_sqlite.cpp "core including SQLite" <<<'#include <sqlite3.h>'
  violation includes core/mesh/uses_json.cpp "core including nlohmann::json" <<<'#include <nlohmann/json.hpp>'
  violation includes storage/uses_catalog.cpp "storage including catalog/" <<<'#include "catalog/catalog.h"'
  violation includes storage/uses_api.h "storage including api/" <<<'#include "api/routes.h"'
  violation includes storage/uses_server.cpp "storage including server/" <<<'#include "../server/serve_command.h"'
  violation includes storage/uses_http.cpp "storage including httplib" <<<'#include <httplib.h>'
  violation includes storage/uses_json.cpp "storage including nlohmann::json" <<<'#include <nlohmann/json.hpp>'
  write catalog/catalog.cpp <<<'#include <sqlite3.h>
#include "storage/model_index.h"
#include "core/mesh/mesh.h"'
  expect_pass includes "catalog/ may include storage/ and core/"
  violation includes catalog/uses_api.cpp "catalog including api/" <<<'#include "api/routes.h"'
  violation includes catalog/uses_server.h "catalog including server/" <<<'#include "server/serve_command.h"'
  violation includes catalog/uses_http.cpp "catalog including httplib" <<<'#include <httplib.h>'
  expect_pass includes "every violating file removed"
  write core/mesh/commented.cpp <<<'// #include "storage/model_index.h" would be wrong here'
  expect_pass includes "an include in a comment is no include"

  # (c) citations
  violation citations core/mesh/cites.h "a comment citing a design section" <<<"// As DESIGN $section 3 says."
  violation citations tests/core/mesh/test_cites.cpp "a test citing DESIGN.md" <<<"// See DESIGN.md $section 4."
  violation citations scripts/cites "a script citing one" <<<"# (DESIGN $section 1)"
  expect_pass citations "every violating file removed"

  # (d) mirror
  violation mirror tests/core/nowhere/test_nothing.cpp "a folder core/ does not have" <<<''
  violation mirror tests/core/test_top.cpp "tests/core/ itself (core/ holds only folders)" <<<''
  violation mirror tests/core/mesh/deeper/test_deeper.cpp "a subfolder core/mesh/ does not have" <<<''
  write tests/core/base/test_result.cpp <<<''
  expect_pass mirror "tests/core/base/ mirrors core/base/"
}

mode="git checkout"
tree="$scratch/git"
mkdir -p "$tree"
git -C "$tree" init -q
run_cases

mode="plain folder"
tree="$scratch/plain"
mkdir -p "$tree"
run_cases

status=0
bash "$check" --root "$tree" misspelt >/dev/null 2>&1 || status=$?
[ "$status" -eq 2 ] || echo "FAIL: an unknown rule should be a usage error (2), not $status" | tee -a "$failures"

if [ -s "$failures" ]; then
  echo "test_check_layout: $(grep -c '^FAIL' "$failures") failure(s)"
  exit 1
fi
echo "test_check_layout: every violation caught, every look-alike passed (git checkout and plain folder)"
