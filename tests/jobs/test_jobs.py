#!/usr/bin/python3
"""One definition per job. For every job of glossa:
  - the program's --help, the Python signature and `glossa batch`'s keys list the options of the
    job's table (glossa.options), with its defaults and its checks, and nothing else;
  - every check refuses the same values with the same message in the program, in Python and in
    a batch job file, and lets the boundaries through;
  - a request naming every file the job can write writes exactly those files, and batch knows
    them all (--dry-run lists what the program then writes);
  - the program and Python, given the same request, write the same bytes and print the same text,
    and refuse a missing input with the same message.
Run by ctest (tests/CMakeLists.txt) as /usr/bin/python3 test_jobs.py, with PYTHONPATH naming the
built module and GLOSSA_PROGRAM the program."""
import atexit
import inspect
import json
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import glossa

PROGRAM = os.environ["GLOSSA_PROGRAM"]
SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
KAK = os.path.join(SOURCE, "scores", "examples", "kak.score")
TUBE_A = os.path.join(SOURCE, "acoustics", "examples", "two_tube_a.csv")
COMMANDS = os.path.join(SOURCE, "biomech", "examples", "ggp_sty_hg.csv")
TMP = tempfile.mkdtemp(prefix="glossa_jobs_")
atexit.register(shutil.rmtree, TMP, True)

# The parameters a Python call has beyond the table's rows (in-memory inputs and callbacks), and
# the one row whose Python default is not the rule's (render computes the exact formants unless
# told formants=False; a path also writes them).
PYTHON_EXTRAS = {"transfer": {"max_formants"}, "formants": {"fs"}, "render": {"pitch"}}
PYTHON_DEFAULT_EXCEPTIONS = {("render", "formants"): True}


def run(args, cwd=None):
    p = subprocess.run([PROGRAM, *args], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def options(job):
    return glossa.options(job)


def help_lines(job):
    """--help's option lines: names → the text after them on that line and the next (the spec)."""
    rc, out, _ = run([job, "--help"])
    assert rc == 0, job
    lines = out.split("\n")
    found = {}
    for i, line in enumerate(lines):
        m = re.match(r"^  (\S+)(.*)$", line)
        if not m or line.startswith("   "):
            continue
        found[m.group(1)] = m.group(2) + " " + (lines[i + 1] if i + 1 < len(lines) else "")
    return found


def expected_spec(o):
    """What --help must show of a row after its names: the check's description and the default."""
    parts = []
    if o.check:
        parts.append(":" + o.check)
    if o.default and o.kind != "flag":
        parts.append("=" + o.default)
    if o.required:
        parts.append(" REQUIRED")
    if o.needs:
        parts.append(" Needs: " + o.needs)
    return parts


def python_default_rule(job, o):
    """A row's Python default by the documented rule (docs/python.md), from the program's default."""
    if (job, o.python) in PYTHON_DEFAULT_EXCEPTIONS:
        return PYTHON_DEFAULT_EXCEPTIONS[(job, o.python)]
    if o.output or o.python in ("model", "targets", "path") or o.kind == "list" or (o.positional and o.required):
        return inspect.Parameter.empty if o.positional and o.required else None
    if o.kind == "flag":
        return o.negated
    if o.kind in ("real", "integer"):
        return None if o.default == "" else float(o.default)
    return None if o.default == "" else o.default


class Tables(unittest.TestCase):
    """The three front ends against the table, for every job."""

    def test_every_job_is_in_the_program_and_in_python(self):
        rc, out, _ = run(["--help"])
        listed = re.findall(r"^  (\w+) ", out.split("Subcommands:")[1], re.M)
        self.assertEqual(listed, glossa.jobs)
        for job in glossa.jobs:
            self.assertTrue(callable(getattr(glossa, job)), job)

    def test_help_lists_the_table(self):
        for job in glossa.jobs:
            with self.subTest(job=job):
                lines = help_lines(job)
                table = {o.names if o.positional else ",".join("-" * (1 if len(k) == 1 else 2) + k for k in o.keys): o
                         for o in options(job)}
                self.assertEqual(set(lines) - {"-h,--help"}, set(table), "options of --help")
                for names, o in table.items():
                    spec = lines[names]
                    for part in expected_spec(o):
                        self.assertIn(part, spec, f"{job} {names}")
                    if not o.default or o.kind == "flag":
                        self.assertNotRegex(spec.split("  ")[0], r"=", f"{job} {names}: no default")

    def test_python_signature_lists_the_table(self):
        for job in glossa.jobs:
            with self.subTest(job=job):
                params = inspect.signature(getattr(glossa, job)).parameters
                rows = [o for o in options(job) if not o.program_only]
                names = {o.python for o in rows}
                extras = set(params) - names - {"progress"}
                self.assertEqual(extras, PYTHON_EXTRAS.get(job, set()), "Python-only parameters")
                for o in rows:
                    self.assertIn(o.python, params)
                    want = python_default_rule(job, o)
                    got = params[o.python].default
                    if isinstance(want, float):
                        self.assertEqual(float(got), want, f"{job} {o.python}")
                    else:
                        self.assertEqual(got, want, f"{job} {o.python}")
                for o in options(job):
                    if o.program_only:
                        self.assertTrue(o.python is None and (o.name[2:] not in params or o.name == "--progress"))


# The inputs each job needs (by row name), a file that does not exist where the job reads a file,
# so that a value the checks let through fails on reading it, after the checks.
MISSING = {
    "transfer": {"AREAS": "nowhere.csv"}, "tube": {"AREAS": "nowhere.csv", "--output": "x.wav"},
    "formants": {"IN": "nowhere.wav"}, "model": {"--model": "nowhere.json"},
    "simulate": {"COMMANDS": "nowhere.csv"}, "render": {"SCORE": "nowhere.score"},
    "check": {"SUITE": "nowhere.toml"},
    "fit": {"VOWEL": "a", "--F1": 700, "--F2": 1200, "--F3": 2600, "--targets": "nowhere.toml"},
    "analyze": {"MOTION": "nowhere.csv"}, "plot": {"--output": "x.svg", "--wav": "nowhere.wav"},
    "batch": {"JOBS": "nowhere.jsonl"},
}


def row(job, name):
    return next(o for o in options(job) if o.name == name)


def program_args(job, values):
    """The command line of a request given by row name → value (True: a flag given)."""
    args = [job]
    for o in options(job):
        if o.name not in values:
            continue
        v = values[o.name]
        if o.positional:
            args.append(str(v))
        elif o.kind == "flag":
            if v:
                args.append(o.name)
        else:
            args += [o.name] + ([str(x) for x in v] if isinstance(v, list) else [str(v)])
    return args


def call(job, values, cwd=None):
    """glossa.JOB(…) of a request given by row name → value, in `cwd`."""
    positional = [values[o.name] for o in options(job) if o.positional and o.name in values]
    kwargs = python_kwargs(job, {k: v for k, v in values.items() if not row(job, k).positional})
    here = os.getcwd()
    os.chdir(cwd or here)
    try:
        return getattr(glossa, job)(*positional, **kwargs)
    finally:
        os.chdir(here)


def python_kwargs(job, values):
    kw = {}
    for o in options(job):
        if o.name in values and not o.program_only:
            v = values[o.name]
            kw[o.python] = (not v) if o.negated else v
    return kw


def batch_line(job, values):
    """The job-file line of a request: the positionals under the command, the options by key (an
    option named as its command — model's --model, formants' --formants — in the command's array)."""
    args = [str(values[o.name]) for o in options(job) if o.positional and o.name in values]
    line = {job: None}
    for o in options(job):
        if o.name in values and not o.positional:
            if o.keys[-1] == job:
                args += [o.name, str(values[o.name])]
            else:
                line[o.keys[-1]] = values[o.name]
    line[job] = args or None
    return json.dumps(line)


def dry_run(lines, cwd):
    path = os.path.join(cwd, "jobs.jsonl")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return run(["batch", path, "--dry-run"], cwd=cwd)


def bad_values(o):
    """Values the row's check refuses, with the program's text of each."""
    if o.range:
        lo, hi = o.range
        step = 1 if o.kind == "integer" else max(abs(hi), 1) * 0.5
        return [hi + step, lo - step]
    if o.check == "POSITIVE":
        return [0, -1]
    if o.check == "NONNEGATIVE":
        return [-1]
    if o.choices or o.check:  # one of the choices, or a text of a form (batch's I/N)
        return ["bogus"]
    return []


def text(v):
    return str(int(v)) if isinstance(v, float) and v == int(v) else str(v)


class Checks(unittest.TestCase):
    """Every check, in the three front ends, with the same words."""

    def check_refused(self, job, o, value):
        values = dict(MISSING[job], **{o.name: value})
        rc, _, err = run(program_args(job, values), cwd=TMP)
        self.assertEqual(rc, 2, f"{job} {o.name} {value}: {err}")
        line = err.split("\n")[0]
        self.assertTrue(line.startswith(o.name + ": "), line)
        with self.assertRaises(ValueError) as c:
            call(job, values)
        self.assertEqual(str(c.exception), line, f"{job} {o.name}")
        if job != "batch":
            rc, _, err = dry_run([batch_line(job, values)], TMP)
            self.assertEqual((rc, err.strip()), (2, f"{TMP}/jobs.jsonl:1: {job}: {line}"))

    def check_accepted(self, job, o, value):
        values = dict(MISSING[job], **{o.name: value})
        rc, _, err = run(program_args(job, values), cwd=TMP)
        self.assertIn("nowhere", err.split(":")[0], f"{job} {o.name} {value}: the input is read: {err}")
        with self.assertRaises(OSError) as c:
            call(job, values)
        self.assertEqual(str(c.exception), err.strip(), f"{job} {o.name}: the same message")
        if job != "batch":
            self.assertEqual(dry_run([batch_line(job, values)], TMP)[0], 0, f"{job} {o.name} {value}")

    def test_batch_takes_every_key(self):
        """A job line giving any option of the job, by any of its names, is a job batch runs."""
        for job in glossa.jobs:
            if job == "batch":
                continue
            lines = []
            for o in options(job):
                if o.positional:
                    continue
                value = True if o.kind == "flag" else ["a", "b"] if o.kind == "list" else \
                    (int(o.range[0]) if o.kind == "integer" else o.range[0]) if o.range else o.default or \
                    (1 if o.kind in ("real", "integer") else "x")
                for key in [k for k in o.keys if k != job]:  # (an option named as its command: its array)
                    line = json.loads(batch_line(job, MISSING[job]))
                    line[key] = value
                    if o.needs:
                        line[o.needs.lstrip("-")] = "x" if row(job, o.needs).kind != "flag" else True
                    for out in options(job):  # each line its own output files (and render's default -o)
                        named = [k for k in out.keys if k in line]
                        if out.output and (named or out.default):
                            for k in named:
                                del line[k]
                            line[key if key in out.keys else out.keys[-1]] = f"out{len(lines)}_{out.keys[-1]}.x"
                    lines.append(json.dumps(line))
            with self.subTest(job=job):
                rc, out, err = dry_run(lines, TMP)
                self.assertEqual(rc, 0, err)
                self.assertEqual(len(out.strip().split("\n")), len(lines))

    def test_every_check(self):
        for job in glossa.jobs:
            for o in options(job):
                if o.program_only or o.name in MISSING[job] and o.positional:
                    continue
                with self.subTest(job=job, option=o.name):
                    for v in bad_values(o):
                        self.check_refused(job, o, v)
                    if o.range:
                        for v in o.range:
                            self.check_accepted(job, o, int(v) if o.kind == "integer" else v)


def files_in(folder):
    out = set()
    for base, _, names in os.walk(folder):
        for n in names:
            out.add(os.path.relpath(os.path.join(base, n), folder))
    return out


def normalised(path):
    """A file's bytes, without what a run's clock puts in them (JUnit's and batch's times)."""
    with open(path, "rb") as f:
        data = f.read()
    return re.sub(rb'time="[0-9.e+-]+"', b'time=""', data)


class Outputs(unittest.TestCase):
    """Each job with every file it writes named: program, Python and batch agree on the files, and
    the program and Python on their bytes and text."""

    @classmethod
    def setUpClass(cls):
        cls.inputs = os.path.join(TMP, "inputs")
        os.makedirs(cls.inputs)
        i = cls.inputs
        rc, _, err = run(["render", KAK, "-o", f"{i}/kak.wav", "--motion", f"{i}/kak_m.csv", "--textgrid",
                          f"{i}/kak.TextGrid", "--areas", f"{i}/kak_a.csv", "--contours", f"{i}/kak_c.csv"])
        assert rc == 0, err
        with open(f"{i}/suite.toml", "w") as f:
            f.write(f'[[case]]\nname = "kak"\nscore = {KAK!r}\n  [[case.expect]]\n  segment = "a"\n'
                    '  F1_hz = [550, 800]\n  source = "area"\n')
        with open(f"{i}/jobs.jsonl", "w") as f:
            f.write(json.dumps({"tube": TUBE_A, "duration": 0.1, "o": "out/a.wav"}) + "\n")
        cls.requests = {
            "transfer": {"AREAS": TUBE_A, "--lossless": True, "--spectrum": "spec.csv", "--fmax": 5000, "--df": 10,
                         "--zeros": "zeros.csv"},
            "tube": {"AREAS": TUBE_A, "--output": "tube.wav", "--duration": 0.2, "--f0": 120, "--seed": 3},
            "formants": {"IN": f"{i}/kak.wav", "--output": "track.Formant", "--format": "praat", "--ceiling": 5500},
            "model": {"--svg": "model.svg", "--modes": True, "--posture": "a", "--output": "modes.csv"},
            "simulate": {"COMMANDS": COMMANDS, "--output": "motion.csv", "--contours": "contours.csv",
                         "--frame": 0.01},
            "render": {"SCORE": KAK, **{o.name: f"render{n}.out" for n, o in enumerate(options("render"))
                                        if o.output}},
            "check": {"SUITE": f"{i}/suite.toml", "--junit": "check.xml"},
            "fit": {"VOWEL": "a", "--F1": 700, "--F2": 1250, "--F3": 2600, "--max-evaluations": 2,
                    "--muscles": "HG", "--no-lips": True, "--output": "fit.toml", "--report": "fit.csv"},
            "analyze": {"MOTION": f"{i}/kak_m.csv", "--textgrid": f"{i}/kak.TextGrid", "--output": "kin.csv"},
            "plot": {"--areas": f"{i}/kak_a.csv", "--output": "areas.svg", "--png": "areas.png"},
            "batch": {"JOBS": f"{i}/jobs.jsonl", "--jobs": 1},
        }

    def test_the_requests_name_every_output(self):
        for job in glossa.jobs:
            if job != "batch":
                self.assertEqual({o.name for o in options(job) if o.output} - set(self.requests[job]), set(), job)

    def run_both(self, job):
        values = self.requests[job]
        a, b = os.path.join(TMP, job, "program"), os.path.join(TMP, job, "python")
        os.makedirs(a)
        os.makedirs(b)
        if job == "batch":  # the job file, and its outputs, in each folder
            for d in (a, b):
                shutil.copy(values["JOBS"], d)
            values = dict(values, JOBS="jobs.jsonl")
        rc, out, err = run(program_args(job, values), cwd=a)
        self.assertEqual(rc, 0, f"{job}: {err}")
        return a, b, out, call(job, values, cwd=b)

    def test_program_python_and_batch_write_the_same_files(self):
        for job in glossa.jobs:
            with self.subTest(job=job):
                a, b, out, result = self.run_both(job)
                written = files_in(a)
                self.assertEqual(written, files_in(b), "the same files")
                for f in written:
                    self.assertEqual(normalised(os.path.join(a, f)), normalised(os.path.join(b, f)), f"{job}: {f}")
                if job == "batch":
                    self.assertEqual(re.sub(r"\(\d+\.\d+ s\)", "", out), re.sub(r"\(\d+\.\d+ s\)", "", result.text))
                    continue
                # batch lists exactly the files the program wrote
                rc, listed, err = dry_run([batch_line(job, self.requests[job])], os.path.join(TMP, job))
                self.assertEqual(rc, 0, err)
                self.assertEqual(set(listed.strip().split("→")[1].split()), written, f"{job}: batch's outputs")
                text_of = {"transfer": lambda r: r.csv(), "check": lambda r: "\n".join(x.line for x in r)}
                if job in text_of:
                    self.assertTrue(out.startswith(text_of[job](result)), f"{job}: the printed text")

    def test_no_other_row_writes_a_file(self):
        """A row the table does not mark as an output writes nothing: each text row of each job,
        given a file name on top of the job's request, leaves no such file (an input then fails to
        be read, a name or list is refused or used as text). An output row without its flag,
        which batch would not know, fails here."""
        for job in glossa.jobs:
            for o in options(job):
                if o.positional or o.output or o.program_only or o.kind not in ("text", "list"):
                    continue
                with self.subTest(job=job, option=o.name):
                    folder = tempfile.mkdtemp(dir=TMP)
                    values = dict(self.requests[job])
                    if job == "batch":
                        shutil.copy(values["JOBS"], folder)
                        values["JOBS"] = "jobs.jsonl"
                    values[o.name] = ["probe1.out", "probe2.out"] if o.kind == "list" else "probe1.out"
                    run(program_args(job, values), cwd=folder)
                    self.assertEqual({"probe1.out", "probe2.out"} & files_in(folder), set(),
                                     f"{job} {o.name} writes a file the table does not name as an output")

    def test_a_missing_input_is_the_same_message(self):
        for job in glossa.jobs:
            with self.subTest(job=job):
                rc, _, err = run(program_args(job, MISSING[job]), cwd=TMP)
                self.assertEqual(rc, 2)
                with self.assertRaises(OSError) as c:
                    call(job, MISSING[job], cwd=TMP)
                self.assertEqual(str(c.exception), err.strip())


class PlannedStop(unittest.TestCase):
    """A stop planned on V–stop–V utterances (fit --closure --contexts): the program and Python
    write the same entry and report, and the entry's recorded command, run again, writes it again."""

    def test_program_python_and_the_recorded_command_agree(self):
        folder = os.path.join(TMP, "planned_stop")
        os.makedirs(folder)
        values = {"VOWEL": "k", "--closure": True, "--contexts": "a,i", "--max-evaluations": 2,
                  "--start-timing": "60,10"}
        out = {f: os.path.join(folder, f) for f in ("p.toml", "p.csv", "y.toml", "y.csv", "again.toml")}
        rc, _, err = run(program_args("fit", dict(values, **{"--output": out["p.toml"], "--report": out["p.csv"]})))
        self.assertIn(rc, (0, 3), err)  # 3: the constraints not met within two evaluations
        result = call("fit", dict(values, **{"--output": out["y.toml"], "--report": out["y.csv"]}))
        self.assertEqual(result.met, rc == 0)
        for a, b in (("p.toml", "y.toml"), ("p.csv", "y.csv")):
            self.assertEqual(normalised(out[a]), normalised(out[b]), a)
        with open(out["p.toml"], encoding="utf-8") as f:
            source = re.search(r'^source = "glossa (.*?) → ', f.read(), re.M).group(1)
        self.assertIn("--contexts a,i --start-lambda", source)
        self.assertIn("--start-timing 60,10", source)
        rc2, _, err = run(source.split() + ["-o", out["again.toml"]])
        self.assertEqual(rc2, rc, err)
        self.assertEqual(normalised(out["again.toml"]), normalised(out["p.toml"]), "the recorded command")


class Transitions(unittest.TestCase):
    """The commands' timing policy reaches the library from every front end: at rate 2 the
    program's, Python's and a batch job's λ commands agree for each policy and differ between
    the two; at rate 1 the policies agree."""

    def commands(self, front_end, rate, policy):
        folder = os.path.join(TMP, "transitions", f"{front_end}_{rate}_{policy}")
        os.makedirs(folder)
        path = os.path.join(folder, "commands.csv")
        values = {"SCORE": KAK, "--rate": rate, "--transitions": policy, "--commands": path,
                  "--output": os.path.join(folder, "x.wav")}
        if front_end == "program":
            rc, _, err = run(program_args("render", values))
            self.assertEqual(rc, 0, err)
        elif front_end == "python":
            call("render", values)
        else:
            with open(os.path.join(folder, "jobs.jsonl"), "w") as f:
                f.write(batch_line("render", values) + "\n")
            rc, _, err = run(["batch", "jobs.jsonl", "--jobs", "1"], cwd=folder)
            self.assertEqual(rc, 0, err)
        with open(path, "rb") as f:
            return f.read()

    def test_the_policy_reaches_the_commands(self):
        got = {(e, r, p): self.commands(e, r, p) for e in ("program", "python", "batch") for r in (1, 2)
               for p in ("scaled", "fixed")}
        for r in (1, 2):
            for p in ("scaled", "fixed"):
                self.assertEqual(got[("python", r, p)], got[("program", r, p)], f"python, rate {r}, {p}")
                self.assertEqual(got[("batch", r, p)], got[("program", r, p)], f"batch, rate {r}, {p}")
        self.assertEqual(got[("program", 1, "scaled")], got[("program", 1, "fixed")])
        self.assertNotEqual(got[("program", 2, "scaled")], got[("program", 2, "fixed")])


if __name__ == "__main__":
    unittest.main(verbosity=2)
