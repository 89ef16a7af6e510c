#!/usr/bin/env bash
# Control characters in what the tools write (issue 12): a scenario name
# holding ESC sequences, BEL, a newline, NUL, C1 controls and a noncharacter
# gives a well-formed SVG (xmllint, else python3's xml.etree), a summary and
# error lines with no control character but the newline that ends a line, and
# JSON that keeps the name exactly; a newline or ESC in a path or an option
# value neither splits nor colours the one-line error.
#   ctrl_chars.sh PLAN CONVERT GEN WORK
set -uo pipefail
plan=$1 convert=$2 gen=$3 work=$4
dir="$work/ctrl-chars"
rm -rf "$dir" && mkdir -p "$dir" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# True when FILE is UTF-8 with no C0 control (but the newline), DEL or C1 control.
clean() {
  python3 -c '
import sys
text = open(sys.argv[1], "rb").read().decode("utf-8")
sys.exit(any((ord(c) < 0x20 and c != "\n") or 0x7f <= ord(c) <= 0x9f or c in "\ufffe\uffff" for c in text))' "$1"
}
# CMD... must exit with STATUS and print exactly one clean line "mpso-TOOL: ..." on stderr, nothing on stdout.
one_clean_line() {
  local status=$1; shift
  "$@" > "$dir/out" 2> "$dir/err" < /dev/null
  local rc=$?
  [[ $rc == "$status" ]] || fail "exit $rc, not $status: $(printf '%q ' "$@")"
  [[ ! -s "$dir/out" ]] || fail "stdout not empty: $(printf '%q ' "$@")"
  [[ $(wc -l < "$dir/err") == 1 && $(tail -c 1 "$dir/err" | od -An -c | tr -d ' ') == '\n' ]] \
    || fail "stderr is not one line: $(printf '%q ' "$@"): $(od -c "$dir/err" | head -5)"
  grep -q '^mpso-[a-z]*: ' "$dir/err" || fail "stderr does not start with the tool's name: $(cat -v "$dir/err")"
  clean "$dir/err" || fail "control characters on stderr: $(printf '%q ' "$@"): $(cat -v "$dir/err")"
}

name=$'\e[31mred\a\nline\u0085\u009b2J\ufffeend'
s="$dir/ctrl.json"
python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
d["name"] = "\u001b[31mred\u0007\nline\u0085\u009b2J\ufffe\u0000end"
json.dump(d, open(sys.argv[2], "w"))' "$(dirname "$0")/../../bench/scenarios/paper-env1.json" "$s" || fail "cannot write the scenario"

# The summary: one escaped name, every line clean.
"$plan" "$s" > "$dir/summary" 2> "$dir/err" || fail "mpso-plan on the name failed: $(cat -v "$dir/err")"
[[ ! -s "$dir/err" ]] || fail "stderr: $(cat -v "$dir/err")"
clean "$dir/summary" || fail "control characters in the summary: $(head -1 "$dir/summary" | cat -v)"
grep -qF 'scenario    \x1b[31mred\x07\x0aline\xc2\x85\xc2\x9b2J\xef\xbf\xbe\x00end (25x25x25' "$dir/summary" \
  || fail "the summary's name is not the escaped name: $(head -1 "$dir/summary")"

# The SVG: well-formed XML, clean, the name escaped the same way.
"$plan" "$s" --svg "$dir/ctrl.svg" > /dev/null || fail "mpso-plan --svg failed"
if command -v xmllint > /dev/null; then
  xmllint --noout "$dir/ctrl.svg" || fail "the SVG is not well-formed XML (xmllint)"
else
  python3 -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])' "$dir/ctrl.svg" || fail "the SVG is not well-formed XML"
fi
clean "$dir/ctrl.svg" || fail "control characters in the SVG"
grep -qF '\x1b[31mred\x07\x0aline' "$dir/ctrl.svg" || fail "the SVG does not show the escaped name"

# JSON (the result, a converted scenario) keeps the name exactly, in JSON's escapes.
"$plan" "$s" --json > "$dir/result.json" || fail "mpso-plan --json failed"
"$convert" "$s" -o "$dir/copy.json" || fail "mpso-convert failed"
python3 -c '
import json, sys
want = "\u001b[31mred\u0007\nline\u0085\u009b2J\ufffe\u0000end"
for f in sys.argv[1:]:
    raw = open(f, "rb").read()
    assert not any(b < 0x20 and b != 0x0a for b in raw), f + ": a raw control byte"
    json.loads(raw)
assert json.load(open(sys.argv[2]))["name"] == want, "the converted name changed"' "$dir/result.json" "$dir/copy.json" \
  || fail "JSON output"

# Errors: a path, option values, an extra argument, a key, invalid UTF-8.
one_clean_line 2 "$plan" "$dir/a"$'\n\e[31m'"b.json"
one_clean_line 2 "$plan" "$s" --preset $'x\ny\e[0m'
one_clean_line 2 "$plan" "$s" --seed $'1\n2'
one_clean_line 2 "$plan" "$s" $'extra\n\e]0;title\a'
one_clean_line 2 "$plan" $'\xff\xfe\x85.json'
one_clean_line 1 "$plan" "$s" --svg "$dir/no/such/"$'\e[2J\n'"dir.svg"
printf '{"name": "k", "grid": [5, 5, 5], "start": [0, 0, 0], "goal": [4, 4, 4], "\\u001b[31m\\n": 1}' > "$dir/key.json"
one_clean_line 2 "$plan" "$dir/key.json"
one_clean_line 2 "$convert" "$s" -o $'out\n\e[31m.txt'
one_clean_line 2 "$gen" $'ur\nban\e[0m' 25 1
echo "control characters: summary, SVG, JSON and 9 error lines clean"
