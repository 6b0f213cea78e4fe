#!/usr/bin/python3
"""The Python module against the glossa program: the same inputs give the same samples and values,
and bad input raises the documented exceptions carrying the program's one-line messages.
Run by ctest (tests/CMakeLists.txt) as: /usr/bin/python3 test_python.py, with PYTHONPATH naming the
built module and GLOSSA_PROGRAM the program."""
import json
import os
import re
import subprocess
import tempfile
import threading
import time
import unittest

import numpy as np

import glossa

PROGRAM = os.environ["GLOSSA_PROGRAM"]
SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(SOURCE, "acoustics", "examples")
KAK = os.path.join(SOURCE, "scores", "examples", "kak.score")
TMP = tempfile.mkdtemp(prefix="glossa_python_")


def run(*args, expect=0):
    """The program's stdout; its exit status must be `expect`."""
    p = subprocess.run([PROGRAM, *args], capture_output=True, text=True)
    if p.returncode != expect:
        raise AssertionError(f"glossa {' '.join(args)}: exit {p.returncode}, {p.stderr}")
    return p.stdout, p.stderr


def tmp(name, text=None):
    path = os.path.join(TMP, name)
    if text is not None:
        with open(path, "w") as f:
            f.write(text)
    return path


def read(path):
    with open(path) as f:
        return f.read()


def csv_rows(path_or_text, is_text=False):
    text = path_or_text if is_text else read(path_or_text)
    lines = text.strip().split("\n")
    return lines[0].split(","), [line.split(",") for line in lines[1:]]


def area_rows(path):
    """An area-function CSV's rows as an array, as a script would load them."""
    lines = [line for line in read(path).split("\n") if line.strip() and not line.startswith("#")]
    return np.array([[float(x) for x in line.split(",")] for line in lines[1:]])


def as_written(samples, peak_dbfs=-1.0):
    """Samples as `writeWav` puts them into a 32-bit float WAV: peak-normalised, then float."""
    factor = 10.0 ** (peak_dbfs / 20) / np.max(np.abs(samples))
    return (factor * samples).astype(np.float32)


class TransferAndTube(unittest.TestCase):
    def test_formants_and_spectrum_as_the_program(self):
        for name in ("two_tube_a.csv", "two_tube_i.csv", "uniform_17.5cm.csv"):
            path = os.path.join(EXAMPLES, name)
            rows = area_rows(path)
            for lossless in (False, True):
                out, _ = run("transfer", path, *(["--lossless"] if lossless else []),
                             "--spectrum", tmp("spec.csv"))
                cli = [r for r in csv_rows(out, True)[1] if r[1]]
                for given in (path, rows, glossa.AreaFunction(rows[:, 0], rows[:, 1])):
                    fm = glossa.transfer(given, lossless=lossless)
                    self.assertEqual(len(fm), len(cli))
                    self.assertEqual([f"{f:.2f}" for f in fm.f], [r[1] for r in cli], name)
                    self.assertEqual([f"{b:.2f}" for b in fm.b], [r[2] for r in cli], name)
                _, spec = csv_rows(tmp("spec.csv"))
                f = np.array([float(r[0]) for r in spec])
                db = glossa.spectrum(path, f, lossless=lossless)
                self.assertEqual([f"{x:.4f}" for x in db], [r[1] for r in spec])

    def test_tube_samples_as_the_program(self):
        for name, extra in (("two_tube_a.csv", ["--duration", "0.2", "--f0", "120"]),
                            ("glide_a_i.csv", [])):
            path = os.path.join(EXAMPLES, name)
            run("tube", path, "-o", tmp("t.wav"), "--float", "--seed", "7", *extra)
            cli = glossa.read_sound(tmp("t.wav"))
            kwargs = dict(seed=7)
            if extra:
                kwargs.update(duration=0.2, f0=120)
            py = glossa.tube(path, **kwargs)
            self.assertEqual(py.fs, cli.fs)
            np.testing.assert_array_equal(as_written(py.samples), cli.samples.astype(np.float32))
            # The same shape given as rows: the same samples, bit for bit.
            rows = area_rows(path)
            np.testing.assert_array_equal(glossa.tube(rows, **kwargs).samples, py.samples)


class FormantTracking(unittest.TestCase):
    def test_track_of_a_wav_as_the_program(self):
        run("tube", os.path.join(EXAMPLES, "glide_a_i.csv"), "-o", tmp("g.wav"))
        out, _ = run("formants", tmp("g.wav"), "--ceiling", "5500")
        sound = glossa.read_sound(tmp("g.wav"))
        track = glossa.formants(sound.samples, sound.fs, ceiling=5500)
        self.assertEqual(track.csv(), out)  # every frame, every value, as written
        header, rows = csv_rows(out, True)
        self.assertEqual(len(track), len(rows))
        np.testing.assert_allclose(track.time, [float(r[0]) for r in rows], atol=5e-7)
        for k in range(5):
            cli_f = np.array([float(r[2 + 2 * k]) if r[2 + 2 * k] else np.nan for r in rows])
            np.testing.assert_allclose(track.f[:, k], cli_f, atol=0.005)
        self.assertEqual(glossa.formants(tmp("g.wav"), ceiling=5500).csv(), out)
        out_praat, _ = run("formants", tmp("g.wav"), "--format", "praat", "--step", "0.01")
        self.assertEqual(glossa.formants(sound, step=0.01).praat(), out_praat)


class Render(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        run("render", KAK, "-o", tmp("kak.wav"), "--float", "--formants", tmp("kak_f.csv"),
            "--areas", tmp("kak_a.csv"), "--motion", tmp("kak_m.csv"), "--forces", tmp("kak_n.csv"),
            "--textgrid", tmp("kak.TextGrid"))
        cls.r = glossa.render(KAK)

    def test_samples_and_values_as_the_program(self):
        r = self.r
        cli = glossa.read_sound(tmp("kak.wav"))
        self.assertEqual(r.fs, cli.fs)
        np.testing.assert_array_equal(as_written(r.audio), cli.samples.astype(np.float32))
        self.assertEqual(r.formants.csv(), read(tmp("kak_f.csv")))
        self.assertEqual(r.areas.csv(), read(tmp("kak_a.csv")))
        self.assertEqual(r.textgrid(), read(tmp("kak.TextGrid")))
        header, rows = csv_rows(tmp("kak_f.csv"))
        np.testing.assert_allclose(r.frame_times, [float(x[0]) for x in rows], atol=5e-7)
        f1 = np.array([float(x[2]) if x[2] else np.nan for x in rows])
        np.testing.assert_allclose(r.formants.f[:, 0], f1, atol=0.005)
        header, rows = csv_rows(tmp("kak_m.csv"))
        m = np.array(rows, dtype=float)
        for i, name in enumerate(("TT", "TB", "TD", "TR")):
            np.testing.assert_allclose(r.landmarks_mm[name], m[:, 1 + 2 * i:3 + 2 * i], atol=5e-5)
        np.testing.assert_allclose(r.contact_force_n, m[:, 11], atol=5e-5)
        header, rows = csv_rows(tmp("kak_n.csv"))
        self.assertEqual([h[:-2] for h in header[1:-1]], r.muscles)
        np.testing.assert_allclose(r.forces_n, np.array(rows, dtype=float)[:, 1:-1], atol=5e-5)
        self.assertEqual(r.contours_mm.shape[0], len(r.frame_times))
        self.assertEqual([s[2] for s in r.segments], ["_", "k", "a", "k", "_"])

    def test_a_list_of_segments_renders_the_same_while_python_runs_on(self):
        segments = [(0.0, 0.1, "_"), (0.1, 0.2, "k"), (0.2, 0.42, "a"), (0.42, 0.52, "k"), (0.52, 0.65, "_")]
        result, ticks = {}, []

        def work():
            result["r"] = glossa.render(segments, pitch=[(0.1, 105), (0.52, 88)])

        worker = threading.Thread(target=work)
        worker.start()
        while worker.is_alive():  # the render releases the GIL: this loop keeps ticking
            ticks.append(time.monotonic())
            time.sleep(0.01)
        worker.join()
        self.assertGreater(len(ticks), 20)
        self.assertLess(np.max(np.diff(ticks)), 0.5)
        np.testing.assert_array_equal(result["r"].audio, self.r.audio)

    def test_audio_is_a_view(self):
        a = self.r.audio
        self.assertFalse(a.flags.owndata)
        self.assertIs(a.base is not None, True)


class Errors(unittest.TestCase):
    def assertRaisesAsProgram(self, exc, call, *args):
        """`call` raises `exc` whose message is the program's stderr line for `args` (exit 2)."""
        _, err = run(*args, expect=2)
        with self.assertRaises(exc) as c:
            call()
        self.assertEqual(str(c.exception), err.strip())

    def test_bad_files(self):
        bad = tmp("bad.csv", "length_cm,area_cm2\n1,2\n1,-3\n")
        self.assertRaisesAsProgram(ValueError, lambda: glossa.transfer(bad), "transfer", bad)
        self.assertRaisesAsProgram(ValueError, lambda: glossa.tube(bad), "tube", bad, "-o", tmp("x.wav"))
        missing = tmp("missing.csv")
        self.assertRaisesAsProgram(OSError, lambda: glossa.transfer(missing), "transfer", missing)
        score = tmp("bad.score", "0 0.1 _\n0.1 0.2 x\n")
        self.assertRaisesAsProgram(ValueError, lambda: glossa.render(score), "render", score, "-o", tmp("x.wav"))
        self.assertRaisesAsProgram(OSError, lambda: glossa.render(tmp("none.score")), "render", tmp("none.score"))
        self.assertRaisesAsProgram(OSError, lambda: glossa.formants(tmp("none.wav")), "formants", tmp("none.wav"))
        self.assertRaisesAsProgram(ValueError, lambda: glossa.formants(score), "formants", score)
        self.assertRaisesAsProgram(OSError, lambda: glossa.formants(TMP), "formants", TMP)  # a directory
        targets = tmp("t.toml", "[phoneme._]\nlambda_mm = { XYZ = 1 }\n")
        self.assertRaisesAsProgram(ValueError, lambda: glossa.render(KAK, targets=targets),
                                   "render", KAK, "--targets", targets)
        self.assertFalse(os.path.exists(tmp("x.wav")))

    def test_paths_the_system_refuses(self):
        long = os.path.join(TMP, "x" * 300 + ".score")  # a name beyond NAME_MAX: OSError, as the program's line
        self.assertRaisesAsProgram(OSError, lambda: glossa.render(long), "render", long, "-o", tmp("x.wav"))
        self.assertRaisesAsProgram(OSError, lambda: glossa.render(KAK, model=long),
                                   "render", KAK, "--model", long, "-o", tmp("x.wav"))
        self.assertRaisesAsProgram(OSError, lambda: glossa.render(KAK, targets=long),
                                   "render", KAK, "--targets", long, "-o", tmp("x.wav"))
        self.assertRaisesAsProgram(OSError, lambda: glossa.model(long), "model", "--model", long)
        self.assertRaisesAsProgram(OSError, lambda: glossa.transfer(long), "transfer", long)
        self.assertRaisesAsProgram(OSError, lambda: glossa.formants(long), "formants", long)
        self.assertRaisesAsProgram(OSError, lambda: glossa.check(long), "check", long)
        suite = tmp("long.toml", f'[[case]]\nname = "a"\nscore = "{"x" * 300}.score"\n'
                    '  [[case.expect]]\n  segment = "a"\n  closure = false\n')
        self.assertRaisesAsProgram(ValueError, lambda: glossa.check(suite), "check", suite)
        self.assertFalse(os.path.exists(tmp("x.wav")))

    def test_bad_arrays_and_arguments(self):
        with self.assertRaisesRegex(ValueError, r"^areas:2: area must be >= 0 cm2$"):
            glossa.transfer(np.array([[1.0, 2.0], [1.0, -3.0]]))
        with self.assertRaisesRegex(ValueError, r"^AreaFunction:1: the value in column 'area_cm2' is not finite$"):
            glossa.AreaFunction([1.0, 1.0], [np.nan, 1.0])
        with self.assertRaisesRegex(ValueError, r"^score:2: unknown phoneme 'x'$"):
            glossa.render([(0, 0.1, "_"), (0.1, 0.2, "x")])
        with self.assertRaisesRegex(ValueError, r"^score:2: gap after the previous segment$"):
            glossa.render([(0, 0.1, "_"), (0.2, 0.3, "a")])
        with self.assertRaisesRegex(ValueError, r"^score:3: F0 must be within 40..800 Hz$"):
            glossa.render([(0, 0.1, "_"), (0.1, 0.3, "a")], pitch=[(0.1, 5)])
        with self.assertRaisesRegex(ValueError, r"^samples:0: "):
            glossa.formants(np.zeros(3), 16000)
        with self.assertRaises(ValueError):
            glossa.formants(np.zeros(10000), 16000, ceiling=10)
        with self.assertRaises(ValueError):
            glossa.tube(os.path.join(EXAMPLES, "two_tube_a.csv"), f0=0)
        with self.assertRaises(ValueError):
            glossa.render(KAK, rate=0)
        with self.assertRaises(TypeError):
            glossa.transfer(None)
        with self.assertRaises(TypeError):
            glossa.render([(0, 0.1)])
        with self.assertRaises(ValueError):
            glossa.formants(np.ones(1000), -1)

    def test_failed_simulation(self):
        # As the program's failing simulation (tests/cli/test_cli.sh): on a tongue 100 times softer whose
        # muscles pull 10⁴ times harder, GGP and STY at −100 mm in 10 ms invert an element.
        text = read(os.path.join(SOURCE, "biomech", "data", "tongue2d.json"))
        text = re.sub(r'"c10_pa": [0-9.]*', '"c10_pa": 10', text)
        text = re.sub(r'"c20_pa": [0-9.]*', '"c20_pa": 5', text)
        text = re.sub(r'"max_force_n": ([0-9.]*)', r'"max_force_n": \1e4', text)
        soft = tmp("soft.json", text)
        targets = tmp("extreme.toml", '[timing]\ntransition_ms = 10\nlead_ms = 0\nvoicing_ramp_ms = 20\n'
                      '[phoneme._]\nsource = "rest"\nlambda_mm = {}\nglottis = "silent"\n'
                      '[phoneme.a]\nsource = "GGP and STY at -100 mm"\nlambda_mm = { GGP = -100, STY = -100 }\n'
                      'lip_height_mm = 25.0\nlip_width_mm = 51.0\nlip_length_mm = 6.0\n')
        score = tmp("a.score", "0 0.05 _\n0.05 0.25 a\n")
        _, err = run("render", score, "--model", soft, "--targets", targets, "-o", tmp("s.wav"), expect=3)
        with self.assertRaises(glossa.SimulationError) as c:
            glossa.render(score, model=soft, targets=targets)
        self.assertEqual("simulation failed: " + str(c.exception), err.strip())
        self.assertIsInstance(c.exception, RuntimeError)


class Interrupt(unittest.TestCase):
    """Ctrl-C (SIGINT, sent 0.3 s into a call that takes seconds) stops the call within a second."""

    def interrupted_within(self, call):
        """Seconds from the signal to the KeyboardInterrupt. The signal is sent by another process
        (it arrives whether or not the call holds the GIL), which prints when it sent it."""
        sender = subprocess.Popen(["/bin/sh", "-c", f"sleep 0.3; kill -INT {os.getpid()}; date +%s.%N"],
                                  stdout=subprocess.PIPE, text=True)
        try:
            with self.assertRaises(KeyboardInterrupt):
                call()
            stopped = time.time()
        finally:
            sent = float(sender.communicate()[0])
        return stopped - sent

    def test_ctrl_c_stops_long_calls(self):
        # Each call takes 3–6 s uninterrupted (a loaded 2-core machine); if the signal were only
        # seen when it returns, the KeyboardInterrupt would come that late.
        segments = [(0.0, 0.1, "_")] + [(0.1 + 0.32 * i + d0, 0.1 + 0.32 * i + d1, p)
                                         for i in range(20) for d0, d1, p in ((0, 0.1, "k"), (0.1, 0.32, "a"))]
        noise = np.random.default_rng(1).standard_normal(16000 * 60)  # 300000 frames at a 0.2-ms step
        for what, call in (("render (tongue)", lambda: glossa.render(segments)),
                           ("tube (waveguide)", lambda: glossa.tube(os.path.join(EXAMPLES, "two_tube_a.csv"),
                                                                    duration=30)),
                           ("formants", lambda: glossa.formants(noise, 16000, step=0.0002))):
            with self.subTest(what):
                self.assertLess(self.interrupted_within(call), 1.0)


class Model(unittest.TestCase):
    def test_geometry_as_the_program(self):
        out, _ = run("model")
        m = glossa.model()
        self.assertIn(f"nodes {len(m.nodes_mm)}, elements {len(m.quads)},", out)
        for name in m.muscles:
            self.assertIn(f"\n{name},{len(m.fibers_mm[name])},", out)
            self.assertIn(f",{m.max_force_n[name]:.1f},", out)
        for name, (x, y) in m.landmarks_mm.items():
            self.assertIn(f"landmark {name}: {x:.1f}, {y:.1f} mm", out)
        for name, points in m.walls_mm.items():
            self.assertIn(f"wall {name}: {len(points)} points", out)
        self.assertEqual(len(m.surface), glossa.render([(0, 0.02, "_")], model=m).contours_mm.shape[1])
        # The geometry is the model file's (metres there, mm here).
        f = json.loads(read(os.path.join(SOURCE, "biomech", "data", "tongue2d.json")))
        np.testing.assert_allclose(m.nodes_mm, np.array(f["nodes"]) * 1e3, rtol=1e-12)
        self.assertEqual([list(q) for q in m.quads], f["elements"])
        self.assertEqual((m.fixed_nodes, m.hyoid_nodes), (f["fixed_nodes"], f["hyoid_nodes"]))
        self.assertEqual(m.max_force_n, {mu["name"]: mu["max_force_n"] for mu in f["muscles"]})
        for w in f["walls"]:
            np.testing.assert_allclose(m.walls_mm[w["name"]], np.array(w["points"]) * 1e3, rtol=1e-12)
        for name, p in f["landmarks"].items():
            np.testing.assert_allclose(m.landmarks_mm[name], np.array(p) * 1e3, rtol=1e-12)
        self.assertAlmostEqual(m.thickness_mm, f["thickness_m"] * 1e3)


class Fit(unittest.TestCase):
    def test_vowel_fit_as_the_program(self):
        out, _ = run("fit", "a", "--F1", "700", "--F2", "1250", "--F3", "2600", "--max-evaluations", "12",
                     "--report", tmp("fit.csv"))
        r = glossa.fit("a", F1=700, F2=1250, F3=2600, max_evaluations=12)
        report = dict(line.split(",") for line in read(tmp("fit.csv")).split("\n")[1:] if line)
        self.assertEqual(r.evaluations, int(report["evaluations"]))
        self.assertEqual(f"{r.effort:.4f}", report["effort"])
        self.assertEqual(f"{r.cost:.6f}", report["cost"])
        for i in range(3):
            self.assertEqual(f"{r.formants_hz[i]:.1f}", report[f"achieved_F{i + 1}_hz"])
        for name, v in r.lambda_mm.items():
            self.assertIn(f"{name} = {v:.1f}", out)
        self.assertEqual(r.entry, out)  # the target-table entry the program writes, with its source
        s, _ = run("fit", "a", "--F1", "700", "--F2", "1250", "--F3", "2600", "--max-evaluations", "3",
                   "--muscles", "HG,SL", "--no-lips", "--start", "@")
        self.assertEqual(glossa.fit("a", F1=700, F2=1250, F3=2600, max_evaluations=3, muscles=["HG", "SL"],
                                    lips=False, start="@").entry, s)
        with self.assertRaises(ValueError) as c:
            glossa.fit("k", F1=700, F2=1250, F3=2600)
        self.assertEqual(str(c.exception), "VOWEL:0: 'k' is not a vowel")


class Check(unittest.TestCase):
    def test_suite_as_the_program(self):
        suite = tmp("suite.toml", f'[[case]]\nname = "kak"\nscore = {KAK!r}\n'
                    '  [[case.expect]]\n  segment = "a"\n  F1_hz = [550, 800]\n  source = "area"\n'
                    '  [[case.expect]]\n  segment = "a"\n  F2_hz = [2000, 2500]\n  source = "audio"\n'
                    '  [[case.expect]]\n  segment = "k"\n  closure = false\n')
        out, _ = run("check", suite, expect=1)  # F2 of /a/ is not 2000-2500 Hz
        results = glossa.check(suite)
        self.assertEqual([r.line for r in results], out.strip().split("\n")[:-1])
        self.assertEqual([r.passed for r in results], [True, False, True])
        with self.assertRaises(OSError):
            glossa.check(tmp("no_suite.toml"))


if __name__ == "__main__":
    unittest.main(verbosity=2)
