#!/usr/bin/python3
"""gravelsph.load_run on a run that the program makes here: a coarse dam break of 0.1 s, with a row of
diagnostics.csv at every step, and a short standing wave with its analysis.

    tests/load_run_reads_a_run.py GRAVELSPH SOURCE_DIR
"""
import pathlib
import re
import subprocess
import sys
import tempfile
import unittest

import numpy as np

GRAVELSPH, SOURCE = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
sys.path.insert(0, str(SOURCE / "python"))
import gravelsph  # noqa: E402

END_TIME, SNAPSHOT_INTERVAL = 0.1, 0.025
work = tempfile.TemporaryDirectory()
WORK = pathlib.Path(work.name)


def run(case, folder, *settings):
    subprocess.run([str(GRAVELSPH), "run", str(SOURCE / "cases" / case), "--out", str(folder), "--threads", "1",
                    *(x for s in settings for x in ("--set", s))], check=True, stdout=subprocess.DEVNULL)


def setUpModule():
    run("dam_break.toml", WORK / "dam_break", "numerics.particle_spacing=0.0057150", f"numerics.end_time={END_TIME}",
        f"output.snapshot_interval={SNAPSHOT_INTERVAL}", "output.diagnostics_interval=0")
    run("standing_wave.toml", WORK / "standing_wave", "numerics.end_time=0.1", "output.snapshot_interval=0.05")
    subprocess.run([str(GRAVELSPH), "analyse", str(WORK / "standing_wave")], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)


class LoadRun(unittest.TestCase):
    def setUp(self):
        self.run = gravelsph.load_run(WORK / "dam_break")
        self.diagnostics = self.run.series["diagnostics"]

    def test_the_series_have_a_row_per_record(self):
        # With output.diagnostics_interval = 0 every step is recorded, and the start.
        steps = self.run.summary["steps"]
        self.assertGreater(steps, 10)
        self.assertEqual(len(self.diagnostics), steps + 1)
        np.testing.assert_array_equal(self.diagnostics["step"], np.arange(steps + 1))
        for name in ("probes", "front"):
            self.assertIn(name, self.run.series)
            np.testing.assert_array_equal(self.run.series[name]["time [s]"], self.diagnostics["time [s]"])

    def test_the_snapshots_are_the_files_at_each_interval(self):
        snapshots = self.run.snapshots
        files = sorted(self.run.path.glob("particles_*.h5"))
        self.assertEqual(len(snapshots), round(END_TIME / SNAPSHOT_INTERVAL) + 1)
        self.assertEqual([s.path for s in snapshots], files)
        # Snapshot k is written at the first step that reaches k intervals.
        dt_max = self.run.summary["max_time_step"]
        for k, s in enumerate(snapshots):
            self.assertEqual(s.attributes["time"], s.time)
            self.assertGreaterEqual(s.time, k * SNAPSHOT_INTERVAL - 1e-12)
            self.assertLess(s.time, k * SNAPSHOT_INTERVAL + dt_max)

    def test_the_fluid_mass_is_the_sum_of_the_snapshots_particle_masses(self):
        by_step = self.diagnostics.set_index("step")
        for s in self.run.snapshots:
            fluid = s["kind"] == 0
            row = by_step.loc[s.step]
            np.testing.assert_allclose(row["time [s]"], s.time, rtol=1e-9)  # the CSV's 10 digits
            self.assertEqual(row["fluid_particles"], np.count_nonzero(fluid))
            self.assertAlmostEqual(row["fluid_mass [kg/m]"] / np.sum(s["mass"][fluid]), 1.0, delta=1e-12)

    def test_the_snapshots_carry_units_version_and_case(self):
        s = self.run.snapshots[-1]
        units = s.units
        for name, unit in (("position", "m"), ("velocity", "m/s"), ("density", "kg/m^3"), ("pressure", "Pa"),
                           ("mass", "kg/m"), ("porosity", "-"), ("kind", ""), ("id", "")):
            self.assertEqual(units[name], unit, name)
        self.assertEqual(s.time_unit, "s")
        self.assertEqual(s["position"].shape, (len(s), 3))
        np.testing.assert_array_equal(s["position"][:, 1], 0.0)
        logged = re.match(r"gravelsph (\S+) \(commit ([^)]+)\):", (self.run.path / "log.txt").read_text())
        self.assertIsNotNone(logged, "log.txt opens with the version and the commit")
        self.assertEqual(s.attributes["gravelsph_version"], logged.group(1))
        if "gravelsph_commit" in s.attributes:
            self.assertRegex(s.attributes["gravelsph_commit"], r"^[0-9a-f]{12}(-dirty)?$")
            self.assertEqual(s.attributes["gravelsph_commit"], logged.group(2))
        self.assertEqual(s.case, self.run.case)

    def test_each_particle_keeps_its_id(self):
        first, last = self.run.snapshots[0], self.run.snapshots[-1]
        n = len(first)
        for s in (first, last):
            np.testing.assert_array_equal(np.sort(s["id"]), np.arange(n))
        # The walls do not move: by id, each is where it started, whatever the order of the arrays.
        order_first, order_last = np.argsort(first["id"]), np.argsort(last["id"])
        walls = first["kind"][order_first] == 1
        self.assertGreater(np.count_nonzero(walls), 0)
        np.testing.assert_array_equal(last["kind"][order_last], first["kind"][order_first])
        np.testing.assert_array_equal(last["position"][order_last][walls], first["position"][order_first][walls])
        np.testing.assert_array_equal(last["mass"][order_last], first["mass"][order_first])

    def test_the_summaries_are_dicts(self):
        self.assertEqual(self.run.case["case"]["name"], "dam_break")
        self.assertEqual(self.run.case["numerics"]["particle_spacing"], 0.005715)
        self.assertFalse(self.run.summary["interrupted"])
        self.assertIsNone(self.run.analysis)
        wave = gravelsph.load_run(WORK / "standing_wave")
        self.assertIn("standing_wave", wave.series)
        self.assertGreater(wave.analysis["theory"]["wave_energy"], 0.0)

    def test_a_folder_that_is_not_a_run_is_refused_by_name(self):
        for path in (WORK, WORK / "missing", WORK / "dam_break" / "log.txt"):
            with self.assertRaisesRegex(gravelsph.NotARunError, re.escape(str(path))):
                gravelsph.load_run(path)
        with self.assertRaisesRegex(KeyError, "no open_channel.csv"):
            self.run.series["open_channel"]


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
