#!/usr/bin/python3
"""The folders are the architecture (docs/architecture.md, "Folders"):
  - every #include of a folder's sources resolves to a folder the table in docs/architecture.md
    lets it include, and the table's arrows all point down (no folder reaches itself again);
  - no library file — outside the jobs layer and the front ends — holds a command-line string
    (an option like "--rate" or a command like "glossa fit" in a string literal): the library
    knows no command line; the jobs layer writes them from its tables.
Run by ctest as: python3 test_layers.py SOURCE_DIR"""
import os
import re
import sys
import tempfile
import unittest

ROOT = os.path.abspath(sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
ARCHITECTURE = os.path.join(ROOT, "docs", "architecture.md")
LIBRARY = ["core", "acoustics", "biomech", "scores", "synth"]  # everything under these
COMMANDS = "transfer|tube|formants|model|simulate|render|check|fit|analyze|plot|batch"


def allowed_includes():
    """folder → the folders it may include, from the table of docs/architecture.md."""
    table = {}
    with open(ARCHITECTURE, encoding="utf-8") as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) >= 3 and re.fullmatch(r"`[a-z/]+/`", cells[0]) and "may include" not in line:
                includes = re.findall(r"`([a-z/]+)/`", cells[2])
                table[cells[0].strip("`").rstrip("/")] = set(includes)
    return table


def sources(folder, below):
    """The .cpp and .h files of a folder, not of the folders `below` it that are rooms of their own."""
    for base, dirs, names in os.walk(os.path.join(ROOT, folder)):
        rel = os.path.relpath(base, ROOT)
        if any(rel == b or rel.startswith(b + "/") for b in below):
            continue
        for n in names:
            if n.endswith((".cpp", ".h")):
                yield os.path.join(base, n)


def strip_comments(code):
    """The code without // and /* */ comments, string literals kept."""
    out, i, n = [], 0, len(code)
    while i < n:
        if code.startswith("//", i):
            i = code.find("\n", i)
            i = n if i < 0 else i
        elif code.startswith("/*", i):
            i = code.find("*/", i) + 2
        elif code[i] == '"':
            j = i + 1
            while j < n and code[j] != '"':
                j += 2 if code[j] == "\\" else 1
            out.append(code[i:j + 1])
            i = j + 1
        elif code[i] == "'":  # a character: 'x' or '\x'
            j = code.find("'", i + (3 if code[i + 1] == "\\" else 2))
            out.append(code[i:j + 1])
            i = j + 1
        else:
            out.append(code[i])
            i += 1
    return "".join(out)


def command_line_strings(path):
    """The string literals of a file that write a command line."""
    literals = re.findall(r'"((?:[^"\\\n]|\\.)*)"', strip_comments(open(path, encoding="utf-8").read()))
    return [s for s in literals
            if re.search(r"(^|[\s(])--[A-Za-z]", s) or re.search(rf"\bglossa ({COMMANDS})\b", s)]


class Layers(unittest.TestCase):
    def test_the_table_covers_every_folder_and_points_down(self):
        table = allowed_includes()
        self.assertGreaterEqual(set(table), {"core", "acoustics", "biomech", "scores", "synth", "synth/plan",
                                             "synth/check", "tools/figures", "tools/jobs", "tools/program",
                                             "tools/python"})
        # Down: the folders can be ordered so that each includes only folders before it.
        order, left = [], dict(table)
        while left:
            ready = [f for f, inc in left.items() if inc <= set(order)]
            self.assertTrue(ready, f"the table's arrows go round: {sorted(left)}")
            order += sorted(ready)
            for f in ready:
                del left[f]

    def test_every_include_is_allowed(self):
        table = allowed_includes()
        folders = sorted(table, key=len, reverse=True)
        for folder, allowed in table.items():
            rooms = [f for f in table if f.startswith(folder + "/")]
            for path in sources(folder, rooms):
                for inc in re.findall(r'^#include "([^"]+)"', open(path, encoding="utf-8").read(), re.M):
                    candidates = [os.path.join(os.path.dirname(path), inc)] + [os.path.join(ROOT, f, inc) for f in folders]
                    found = next((c for c in candidates if os.path.isfile(c)), None)
                    if found is None:
                        continue  # generated in the build (the viewer's assets)
                    rel = os.path.relpath(found, ROOT)
                    target = next(f for f in folders if rel.startswith(f + "/"))
                    with self.subTest(file=os.path.relpath(path, ROOT), include=inc):
                        self.assertIn(target, allowed | {folder}, f"{folder} may not include {target}")

    def test_the_library_writes_no_command_line(self):
        found = {}
        for folder in LIBRARY:
            for path in sources(folder, []):
                if strings := command_line_strings(path):
                    found[os.path.relpath(path, ROOT)] = strings
        self.assertEqual(found, {})

    def test_the_command_line_check_sees_one(self):
        # The check itself: the strings the fits used to write are found, comments are not.
        self.assertTrue(re.search(r"(^|[\s(])--[A-Za-z]", " --tolerance %g"))
        with tempfile.NamedTemporaryFile("w", suffix=".h") as probe:
            probe.write('// "glossa fit a --F1 700" in a comment\nconst char q = \'"\';\n'
                        'const char* c = "glossa fit a --F1 700";  /* "--x" */\n')
            probe.flush()
            self.assertEqual(command_line_strings(probe.name), ["glossa fit a --F1 700"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
