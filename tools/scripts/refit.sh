#!/usr/bin/env bash
# Re-runs the `glossa fit` command each entry of a target table records in its `source`, and
# compares the entry it gives with the table's (--check), or writes the refitted table.
#   tools/scripts/refit.sh --check [--only P,…] [TABLE]    exit 1 when an entry does not reproduce (a diff is printed)
#   tools/scripts/refit.sh [--only P,…] [TABLE] > NEW.toml  every fitted entry replaced by what its command gives now
# TABLE: scores/data/targets.toml by default. The program: $GLOSSA, else build/tools/glossa. Vowels
# are refitted first, two at a time (the stops' plans use the vowels' targets, read from TABLE).
# Entries whose source is not a `glossa fit` command (silence, the schwa, /g/ "as /k/") are kept.
# An entry reproduces with the build that made it (g++, Release: tools/test.sh's first build):
# another compiler's rounding can end a fit's search elsewhere.
set -euo pipefail
cd "$(dirname "$0")/../.."
check=0 only="" table=scores/data/targets.toml
while [ $# -gt 0 ]; do
  case $1 in
    --check) check=1 ;;
    --only) only=$2; shift ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) table=$1 ;;
  esac
  shift
done
G=${GLOSSA:-build/tools/glossa}
[ -x "$G" ] || { echo "refit: no program at $G (build first, or set GLOSSA)"; exit 2; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
# The fitted entries, vowels before stops: PHONEME<TAB>STOP<TAB>COMMAND (the source up to " → ").
/usr/bin/python3 - "$table" "$only" >"$work/commands" <<'EOF'
import sys, tomllib
table, only = sys.argv[1], [p for p in sys.argv[2].split(",") if p]
with open(table, "rb") as f:
    doc = tomllib.load(f)
rows = []
for ph, e in doc.get("phoneme", {}).items():
    src = e.get("source", "")
    if not src.startswith("glossa fit ") or (only and ph not in only):
        continue
    rows.append((bool(e.get("stop", False)), ph, src.split(" → ")[0]))
for stop, ph, cmd in sorted(rows):
    print(f"{ph}\t{int(stop)}\t{cmd}")
EOF
[ -s "$work/commands" ] || { echo "refit: no fitted entry in $table${only:+ among $only}"; exit 2; }
fit_one() {  # line number of $work/commands
  local ph stop cmd
  IFS=$'\t' read -r ph stop cmd < <(sed -n "$1p" "$work/commands")
  local args; read -r -a args <<<"${cmd#glossa }"
  if "$G" "${args[@]}" --targets "$table" -o "$work/$1.toml" 2>"$work/$1.log"; then
    echo "refit: $ph: $(tail -1 "$work/$1.log")" >&2
  else
    echo "refit: $ph: the command failed (exit $?): $(tail -1 "$work/$1.log")" >&2
  fi
}
export -f fit_one; export G work table
n=$(wc -l <"$work/commands")
vowels=$(awk -F'\t' '$2 == 0' "$work/commands" | wc -l)
[ "$vowels" -gt 0 ] && seq 1 "$vowels" | xargs -P 2 -I{} bash -c 'fit_one {}'
[ "$n" -gt "$vowels" ] && seq $((vowels + 1)) "$n" | xargs -P 2 -I{} bash -c 'fit_one {}'
# Compare (or merge) the entries as TOML values, not as text.
/usr/bin/python3 - "$table" "$work" "$check" <<'EOF'
import os, re, sys, tomllib
table, work, check = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
with open(table, "rb") as f:
    old = tomllib.load(f)["phoneme"]
lines = open(os.path.join(work, "commands")).read().splitlines()
new, bad, failed = {}, 0, 0
for i, line in enumerate(lines, 1):
    ph = line.split("\t")[0]
    path = os.path.join(work, f"{i}.toml")
    if not os.path.exists(path):
        print(f"refit: {ph}: no entry (the command failed)", file=sys.stderr); bad += 1; failed += 1; continue
    text = open(path).read()
    got = tomllib.loads(text)["phoneme"]
    got = next(iter(got.values()))
    new[ph] = text
    out = sys.stdout if check else sys.stderr
    if got != old[ph]:
        bad += 1
        print(f"refit: {ph} does not reproduce:", file=out)
        for k in sorted(set(got) | set(old[ph])):
            if got.get(k) != old[ph].get(k):
                print(f"  {k}: table {old[ph].get(k)!r}\n  {' ' * len(k)}  now  {got.get(k)!r}", file=out)
    else:
        print(f"refit: {ph} reproduces", file=out)
if check:
    print(f"refit: {len(lines) - bad} of {len(lines)} entries reproduce")
    sys.exit(1 if bad else 0)
# Without --check: the table with each refitted entry in place of its old one (the comments above
# an entry are kept, those inside it go with it).
text = open(table).read()
for ph, entry in new.items():
    key = ph if re.fullmatch(r"[A-Za-z0-9_-]+", ph) else '"' + ph + '"'
    m = re.search(r"^\[phoneme\." + re.escape(key) + r"\]\n(?:(?!\[).*\n?)*", text, re.M)
    if m:
        text = text[:m.start()] + entry + ("\n" if m.group(0).endswith("\n\n") else "") + text[m.end():]
sys.stdout.write(text)
sys.exit(1 if failed else 0)
EOF
