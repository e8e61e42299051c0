"""Unit tests of postprocess/'s pure functions: the analytical drafts against
textbook closed forms, the Mohr-Coulomb strength and fit, the UCS summary, the
calibration objective, the merge of a case's segment CSVs, the draft's trend and the
disturbed cross-section.

usage: PYTHONPATH=postprocess /usr/bin/python3 tests/python/test_postprocess_units.py
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
from clay_workflow.tillage import analytical
from clay_workflow.lab import calibration
from clay_workflow.study import bin_phases, runner, segment_cost
from clay_workflow.lab import shear
from clay_workflow.tillage import metrics as tillage
from clay_workflow.lab import triaxial, triaxial_cell, ucs
from clay_workflow.io import cli


class McKyesAgainstRankine(unittest.TestCase):
    """A smooth (delta = 0, c_a = 0) vertical (alpha = 90 deg) wide blade is
    Rankine's passive wall: the McKyes-Ali minimum over the failure angle must
    give the passive force (e.g. Craig, Soil Mechanics, passive earth
    pressure): P = K_p gamma d^2 / 2 + 2 c d sqrt(K_p), K_p = tan^2(45 + phi/2),
    per unit width, at the Rankine failure angle 45 - phi/2 from the horizontal."""

    def draft(self, gamma, c, phi, d=0.2, w=1.0):
        return analytical.mckyes(90.0, w, d, gamma, c, phi, 0.0, 0.0, crescent=False)

    def test_weightless_undrained_clay_is_2cd(self):
        h, beta = self.draft(gamma=0.0, c=10.0, phi=0.0)
        self.assertAlmostEqual(h, 2 * 10.0 * 0.2, places=6)  # kN
        self.assertAlmostEqual(beta, 45.0, places=6)

    def test_cohesionless_sand_is_half_kp_gamma_d2(self):
        h, beta = self.draft(gamma=18.0, c=0.0, phi=30.0)
        kp = math.tan(math.radians(60.0)) ** 2  # 3
        self.assertAlmostEqual(h, 0.5 * kp * 18.0 * 0.2 ** 2, places=4)
        self.assertAlmostEqual(beta, 30.0, places=6)

    def test_undrained_clay_with_weight_adds_both_terms(self):
        # phi = 0: N_gamma = 1/2 at every beta, N_c = 2 at 45 deg
        h, _ = self.draft(gamma=18.0, c=10.0, phi=0.0)
        self.assertAlmostEqual(h, 18.0 * 0.2 ** 2 / 2 + 2 * 10.0 * 0.2, places=6)

    def test_cohesive_frictional_soil_with_weight(self):
        # both terms are minimal at the same beta = 45 - phi/2 for a smooth vertical wall
        h, _ = self.draft(gamma=15.0, c=20.0, phi=25.0)
        kp = math.tan(math.radians(45 + 12.5)) ** 2
        expected = kp * 15.0 * 0.2 ** 2 / 2 + 2 * 20.0 * 0.2 * math.sqrt(kp)
        self.assertAlmostEqual(h, expected, delta=1e-4 * expected)


class McKyesSideCrescents(unittest.TestCase):
    args = dict(alpha_deg=45.0, d=0.2, gamma_kNm3=15.0, c_kPa=20.0, phi_deg=25.0,
                delta_deg=20.0, ca_kPa=5.0)

    def test_a_wide_blade_has_no_crescent_to_speak_of(self):
        wide3, _ = analytical.mckyes(w=1000.0, crescent=True, **self.args)
        wide2, _ = analytical.mckyes(w=1000.0, crescent=False, **self.args)
        self.assertAlmostEqual(wide3 / wide2, 1.0, delta=1e-3)

    def test_a_narrow_tine_needs_more_draft_per_width(self):
        per_width = [analytical.mckyes(w=w, crescent=True, **self.args)[0] / w for w in (0.5, 0.1, 0.02)]
        self.assertLess(per_width[0], per_width[1])
        self.assertLess(per_width[1], per_width[2])
        narrow2, _ = analytical.mckyes(w=0.02, crescent=False, **self.args)
        self.assertGreater(per_width[2] * 0.02, 2 * narrow2)


class MohrCoulomb(unittest.TestCase):
    def test_fit_recovers_an_exact_line(self):
        sigma = [25.0, 50.0, 100.0, 200.0]
        tau = [20.0 + s * math.tan(math.radians(30.0)) for s in sigma]
        f = shear.fit_mohr_coulomb(sigma, tau)
        self.assertAlmostEqual(f["c_kPa"], 20.0, places=9)
        self.assertAlmostEqual(f["phi_deg"], 30.0, places=9)
        self.assertAlmostEqual(f["c_se_kPa"], 0.0, places=6)
        self.assertAlmostEqual(f["r2"], 1.0, places=12)

    def test_fit_standard_errors_of_a_noisy_line(self):
        # residuals +1, -1, -1, +1 about tau = 10 + sigma: s^2 = 4/2 = 2
        sigma = [0.0, 1.0, 2.0, 3.0]
        tau = [11.0, 10.0, 11.0, 14.0]
        f = shear.fit_mohr_coulomb(sigma, tau)
        # by hand: mean sigma 1.5, mean tau 11.5, Sxx = 5, Sxy = 5: slope 1, c = 10;
        # s^2 = 2, se(c) = sqrt(s^2 (1/4 + 1.5^2/5)) = sqrt(1.4), se(slope) = sqrt(2/5)
        self.assertAlmostEqual(f["c_kPa"], 10.0, places=9)
        self.assertAlmostEqual(f["phi_deg"], 45.0, places=9)
        self.assertAlmostEqual(f["c_se_kPa"], math.sqrt(1.4), places=9)
        self.assertAlmostEqual(f["phi_se_deg"], math.degrees(math.sqrt(0.4) / 2), places=9)

    def test_fit_refuses_one_normal_stress(self):
        with self.assertRaises(ValueError):
            shear.fit_mohr_coulomb([50.0, 50.0], [30.0, 31.0])


class TriaxialPeakWindow(unittest.TestCase):
    """The peak read off the deviator averaged over a window of axial strain: a one-row spike on
    a plateau of 100 kPa does not set it, the raw curve's is the spike; window 0 is the raw curve."""

    def curve(self):
        eps = [0.001 * k for k in range(101)]
        q = [min(100.0, 4000.0 * e) for e in eps]
        q[60] = 180.0  # a slip's top, one row
        n = len(eps)
        return {"axial_strain": eps, "deviator_kPa": q, "volumetric_strain": [0.0] * n,
                "sigma_x_kPa": [50.0] * n, "sigma_y_kPa": [50.0] * n}

    def test_window_averages_the_spike_out(self):
        d = self.curve()
        raw = triaxial.summarize(d)
        smooth = triaxial.summarize(d, peak_window=0.0205)  # 21 rows: the spike adds 80/21 kPa
        self.assertEqual(raw["peak_deviator_kPa"], 180.0)
        self.assertAlmostEqual(smooth["peak_deviator_kPa"], 100.0 + 80.0 / 21, places=9)
        self.assertEqual(triaxial.summarize(d, peak_window=0.0), raw)

    def test_smoothed_is_a_centred_mean(self):
        eps, q = [0.0, 0.001, 0.002, 0.003, 0.004], [0.0, 10.0, 0.0, 10.0, 0.0]
        self.assertEqual(triaxial.smoothed(eps, q, 0.0), q)
        for a, b in zip(triaxial.smoothed(eps, q, 0.0021), [5.0, 10 / 3, 20 / 3, 10 / 3, 5.0]):
            self.assertAlmostEqual(a, b, places=12)


class TriaxialScatter(unittest.TestCase):
    """The packing scatter (lab.triaxial_scatter) of three synthetic packings of an exact
    Mohr-Coulomb material whose c differs between them: each packing's c and phi recovered, the
    mean and sample standard deviation, and the packings a calibration needs."""

    @staticmethod
    def write_run(folder, c, phi, walls=1.0):
        """Three tests of an exact Mohr-Coulomb material; the side walls hold `walls` times
        the cell pressure (1: drained)."""
        n = math.tan(math.radians(45 + phi / 2))
        for s3 in (0, 50, 100):
            q_f = s3 * (n * n - 1) + 2 * c * n  # sigma1 - sigma3 at failure
            d = os.path.join(folder, f"sigma3_{s3}")
            os.makedirs(d)
            lateral = walls * s3
            with open(os.path.join(d, "triaxial_raw.csv"), "w") as f:
                f.write("axial_strain,deviator_kPa,volumetric_strain,sigma1_kPa,sigma_x_kPa,sigma_y_kPa,time_s\n")
                for k in range(101):
                    e = 0.001 * k
                    q = min(q_f, q_f * e / 0.02)
                    f.write(f"{e},{q},0,{lateral + q},{lateral},{lateral},{e}\n")

    def test_three_packings(self):
        from clay_workflow.lab import triaxial_scatter as ts
        with tempfile.TemporaryDirectory() as tmp:
            runs = []
            for k, c in enumerate((90.0, 100.0, 110.0)):
                runs.append(os.path.join(tmp, f"seed{k}"))
                self.write_run(runs[-1], c, 10.0)
            r = ts.scatter(runs, [0.0])["0"]
            for n, c in zip(r["packings"], (90.0, 100.0, 110.0)):
                self.assertAlmostEqual(n["c_kPa"], c, places=6)
                self.assertAlmostEqual(n["phi_deg"], 10.0, places=6)
                self.assertAlmostEqual(n["mohr_coulomb_over_ucs"], 1.0, places=6)
            self.assertAlmostEqual(r["c_kPa"]["mean"], 100.0, places=6)
            self.assertAlmostEqual(r["c_kPa"]["sd"], 10.0, places=6)
            # (2 x 10 / (0.2 x 100))^2 = 1; phi does not scatter: one packing
            self.assertEqual(r["c_kPa"]["packings_needed"], 1)
            self.assertEqual(r["phi_deg"]["packings_needed"], 0)
            self.assertEqual(ts.packings_needed("phi_deg", 10.0, 8.0), 16)
            with self.assertRaises(cli.UserError) as e:
                ts.parse(runs + ["--windows", "0.1", "--out", os.path.join(tmp, "out")])
            self.assertIn("--windows = 0.1", str(e.exception))

    def test_an_undrained_run_stands_at_the_cell_pressure(self):
        # walls that held half the cell pressure (the effective stress of an undrained test):
        # the circles are read at the cell pressure, so the envelope is the material's
        from clay_workflow.lab import triaxial_scatter as ts
        with tempfile.TemporaryDirectory() as tmp:
            run = os.path.join(tmp, "seed0")
            self.write_run(run, 100.0, 10.0, walls=0.5)
            drained = ts.packing_numbers(run, 0.0)
            with open(os.path.join(run, "summary.json"), "w") as f:
                json.dump({"drainage": "undrained"}, f)
            undrained = ts.packing_numbers(run, 0.0)
            self.assertAlmostEqual(undrained["c_kPa"], 100.0, places=6)
            self.assertAlmostEqual(undrained["phi_deg"], 10.0, places=6)
            self.assertGreater(drained["phi_deg"], 15.0)  # the same peaks over half the stress


class TriaxialMohrCoulomb(unittest.TestCase):
    """The envelope of the Mohr circles recovers c and phi of an exact Mohr-Coulomb material,
    sigma1 = sigma3 tan^2(45 + phi/2) + 2 c tan(45 + phi/2), and its unconfined strength."""

    def test_exact_material(self):
        c, phi = 163.0, 6.744
        k = math.tan(math.radians(45 + phi / 2))
        s3 = [0.0, 50.0, 70.0, 100.0]
        fit = triaxial.fit_mohr_coulomb(s3, [x * k * k + 2 * c * k for x in s3])
        self.assertAlmostEqual(fit["c_kPa"], c, places=9)
        self.assertAlmostEqual(fit["phi_deg"], phi, places=9)
        self.assertLess(fit["c_se_kPa"], 1e-6)
        self.assertAlmostEqual(triaxial.mohr_coulomb_ucs(c, phi), 2 * c * k, places=9)

    def test_standard_errors_from_scatter(self):
        # scatter of +-5 kPa about a 30-degree material: errors of the order of the scatter
        k = math.tan(math.radians(60))
        s3 = [0.0, 50.0, 70.0, 100.0]
        s1 = [x * k * k + 2 * 20 * k + d for x, d in zip(s3, (5, -5, -5, 5))]
        fit = triaxial.fit_mohr_coulomb(s3, s1)
        self.assertTrue(0 < fit["c_se_kPa"] < 10 and 0 < fit["phi_se_deg"] < 3)
        self.assertTrue(math.isnan(triaxial.fit_mohr_coulomb([0, 50], [100, 300])["c_se_kPa"]))

    def test_strength_falling_with_confinement_has_no_angle(self):
        with self.assertRaises(ValueError):
            triaxial.fit_mohr_coulomb([0, 50, 100], [300, 280, 260])

    def test_phi_floor_gives_the_undrained_strength(self):
        # undrained circles whose deviator falls with sigma3 (360, 340, 350 kPa): with the floor
        # the constrained line has b = 1, phi 0 and c the mean half deviator, 175 kPa
        s3 = [50.0, 70.0, 100.0]
        fit = triaxial.fit_mohr_coulomb(s3, [x + q for x, q in zip(s3, (360.0, 340.0, 350.0))], phi_floor=True)
        self.assertEqual(fit["phi_deg"], 0.0)
        self.assertTrue(fit["phi_at_floor"])
        self.assertAlmostEqual(fit["c_kPa"], 175.0, places=9)
        # standard error of the mean half deviator: sd of (180, 170, 175) / sqrt(3)
        self.assertAlmostEqual(fit["c_se_kPa"], 5.0 / math.sqrt(3), places=9)
        # a growing strength is not touched by the floor
        k = math.tan(math.radians(45 + 6.744 / 2))
        exact = [x * k * k + 2 * 163 * k for x in s3]
        self.assertEqual(triaxial.fit_mohr_coulomb(s3, exact, phi_floor=True),
                         triaxial.fit_mohr_coulomb(s3, exact))
        self.assertFalse(triaxial.fit_mohr_coulomb(s3, exact)["phi_at_floor"])

    def test_summary_of_a_curve(self):
        # a linear rise to 200 kPa at 2 % then softening: E50 is the slope, 10 MPa
        eps = [i * 0.001 for i in range(41)]
        q = [1e4 * e if e <= 0.02 else 200 - 2e3 * (e - 0.02) for e in eps]
        d = {"axial_strain": eps, "deviator_kPa": q, "volumetric_strain": [0.001 - e / 10 for e in eps],
             "sigma1_kPa": [50 + x for x in q], "sigma_x_kPa": [50.0] * 41, "sigma_y_kPa": [52.0] * 41,
             "time_s": eps}
        s = triaxial.summarize(d)
        self.assertEqual(s["peak_deviator_kPa"], 200)
        self.assertAlmostEqual(s["strain_at_peak"], 0.02)
        self.assertAlmostEqual(s["sigma3_at_peak_kPa"], 51.0)
        self.assertAlmostEqual(s["sigma1_at_peak_kPa"], 251.0)
        self.assertTrue(s["failed"])
        self.assertAlmostEqual(s["e50_kPa"], 1e4, places=6)
        self.assertAlmostEqual(s["largest_compaction"], 0.001)
        self.assertAlmostEqual(s["sigma3_deviation"], 0.0)
        # a curve on a plateau at its end has reached its strength; one still rising has not
        flat = dict(d, deviator_kPa=[min(1e4 * e, 200.0) for e in eps])
        self.assertTrue(triaxial.summarize(flat)["failed"])
        rising = dict(d, deviator_kPa=[1e4 * e for e in eps])
        self.assertFalse(triaxial.summarize(rising)["failed"])


class ConfinedEnvelope(unittest.TestCase):
    def test_the_unconfined_circle_is_left_out(self):
        # confined circles on sigma1 = 100 + 3 sigma3 (phi 30 deg, c = 100 / (2 sqrt 3)); the
        # unconfined one far off that line does not move the fit
        circles = [(0.0, 0.0, 40.0)] + [(s, s, 100.0 + 3.0 * s) for s in (50.0, 70.0, 100.0)]
        f = triaxial.confined_envelope(circles)
        self.assertAlmostEqual(f["phi_deg"], 30.0, places=9)
        self.assertAlmostEqual(f["c_kPa"], 100.0 / (2 * math.sqrt(3.0)), places=9)

    def test_no_envelope_from_one_confining_stress(self):
        self.assertIsNone(triaxial.confined_envelope([(0.0, 0.0, 40.0), (50.0, 50.0, 200.0)]))
        self.assertIsNone(triaxial.confined_envelope([(50.0, 50.0, 200.0), (50.0, 50.0, 210.0)]))

    def test_strength_that_falls_is_the_undrained_floor(self):
        f = triaxial.confined_envelope([(50.0, 50.0, 350.0), (100.0, 100.0, 390.0)])
        self.assertTrue(f["phi_at_floor"])
        self.assertAlmostEqual(f["c_kPa"], (300.0 + 290.0) / 4, places=9)

    def test_mean_and_sample_standard_deviation(self):
        m, sd = triaxial.mean_sd([1.0, 2.0, 3.0, 6.0])
        self.assertAlmostEqual(m, 3.0, places=12)
        self.assertAlmostEqual(sd, math.sqrt((4 + 1 + 0 + 9) / 3), places=12)
        self.assertTrue(math.isnan(triaxial.mean_sd([5.0])[1]))


class TriaxialCellWalls(unittest.TestCase):
    """The smooth cell: the wall type's friction and cohesion are 0, the soil's as the fragments
    in effect give them (a calibration fragment's fix replaces the soil fragment's)."""

    def test_cell_fragment(self):
        d = tempfile.mkdtemp()
        soil = os.path.join(HERE, "..", "..", "input", "soils", "hard-dry.liggghts")
        params = os.path.join(d, "params.liggghts")
        with open(params, "w") as f:
            f.write("unfix clay_coefficientFriction\nfix cal_coefficientFriction all property/global "
                    "coefficientFriction peratomtypepair 3 0.3 0.3 0.2 0.3 0.3 0.2 0.2 0.2 0.2\n")
        path = triaxial_cell.cell_fragment([soil, params], d)
        from clay_workflow.io.deck_io import read_fragment
        text = open(path).read()
        self.assertIn("unfix cal_coefficientFriction", text)
        self.assertIn("unfix clay_clayCohesion", text)
        _, props = read_fragment(path)
        self.assertEqual(props["coefficientFriction"], [[0.3, 0.3, 0], [0.3, 0.3, 0], [0, 0, 0]])
        self.assertEqual(props["clayCohesion"][0][:2], [163000.0, 163000.0])
        self.assertEqual(props["clayCohesion"][2], [0, 0, 0])
        shutil.rmtree(d)


class FragmentsInTheCLocale(unittest.TestCase):
    """VTK's import sets the process's LC_CTYPE to C (so a pull's metrics, which read the dumps,
    ran in an ASCII locale): a fragment whose header holds non-ASCII text (a published one has
    "337 \u00b1 30 kPa") is still read, because the package opens its text files as UTF-8."""

    def test_read_fragment_after_setlocale_c(self):
        import locale
        from clay_workflow.io.deck_io import read_fragment
        d = tempfile.mkdtemp()
        path = os.path.join(d, "fragment.liggghts")
        with open(path, "w", encoding="utf-8") as f:
            f.write("# unconfined peak 337 \u00b1 30 kPa, phi 25.0 \u00b0\nvariable clayCohesionUpperKPa equal 163\n")
        before = locale.setlocale(locale.LC_CTYPE)
        try:
            locale.setlocale(locale.LC_CTYPE, "C")
            self.assertEqual(locale.getpreferredencoding(False).lower().replace("-", ""), "ansi_x3.41968")
            variables, _ = read_fragment(path)
        finally:
            locale.setlocale(locale.LC_CTYPE, before)
        self.assertEqual(variables["clayCohesionUpperKPa"], 163.0)
        shutil.rmtree(d)


class NegativeNumbersAreValues(unittest.TestCase):
    def test_shielded(self):
        self.assertEqual(cli.argv_with_negative_numbers(["--sigma3", "-25e3", "-1", "-.5", "--out", "-x"]),
                         ["--sigma3", " -25e3", " -1", " -.5", "--out", "-x"])
        self.assertEqual(float(" -25e3"), -25e3)


class UcsSummary(unittest.TestCase):
    def test_peak_and_secant_modulus_of_a_bilinear_curve(self):
        # 10 MPa up to 100 kPa at 1 % strain, then softening
        strain = [i * 0.001 for i in range(21)]
        stress = [1e4 * e if e <= 0.01 else 100.0 - 2e3 * (e - 0.01) for e in strain]
        s = ucs.summarize(strain, stress)
        self.assertAlmostEqual(s["peak_stress_kPa"], 100.0, places=9)
        self.assertAlmostEqual(s["strain_at_peak"], 0.01, places=12)
        self.assertAlmostEqual(s["secant_modulus_MPa"], 10.0, places=9)
        self.assertTrue(s["failed"])

    def test_a_curve_still_rising_at_its_end_has_not_failed(self):
        strain = [i * 0.001 for i in range(41)]
        rising = ucs.summarize(strain, [1e4 * e for e in strain])
        self.assertFalse(rising["failed"])  # its "peak" is the last point: a lower bound
        self.assertAlmostEqual(rising["strain_end"], 0.04, places=12)
        self.assertAlmostEqual(rising["strain_step"], 0.001, places=12)
        late = ucs.summarize(strain, [1e4 * e if e <= 0.037 else 370.0 - 1e3 * (e - 0.037) for e in strain])
        self.assertFalse(late["failed"])  # a peak in the last tenth of the test is not one


class CalibrationObjective(unittest.TestCase):
    curve = ([i * 0.001 for i in range(21)], [1e4 * i * 0.001 if i <= 10 else 100.0 for i in range(21)])

    def test_a_hit_is_zero_and_a_miss_its_squared_relative_error(self):
        self.assertAlmostEqual(calibration.target_objective((100.0, None), self.curve, 0.0), 0.0, places=12)
        self.assertAlmostEqual(calibration.target_objective((125.0, None), self.curve, 0.0), 0.2 ** 2, places=12)
        # with an E50 target: + weight x (10/20 - 1)^2
        self.assertAlmostEqual(calibration.target_objective((100.0, 20.0), self.curve, 2.0), 2 * 0.25, places=12)

    def test_a_curve_too_short_to_judge_is_infinite(self):
        self.assertEqual(calibration.target_objective((100.0, None), ([0, 0.001], [0, 10]), 0.0), float("inf"))


class ShearSummary(unittest.TestCase):
    def test_a_peak_before_the_end_is_a_failure_a_rising_curve_is_not(self):
        u = [0.001 * k for k in range(100)]
        peaked = [min(k, 30) - 0.1 * max(k - 30, 0) for k in range(100)]
        rising = [0.5 * k for k in range(100)]
        flat = [0.0] * 100
        s = shear.summarize(u, peaked, flat, flat)
        self.assertTrue(s["failed"])
        self.assertAlmostEqual(s["displacement_at_peak_m"], 0.030)
        self.assertFalse(shear.summarize(u, rising, flat, flat)["failed"])


class FailedCandidates(unittest.TestCase):
    def test_a_failed_run_is_reported_with_its_error(self):
        run_dir = tempfile.mkdtemp(prefix="clay-failed-")
        self.addCleanup(shutil.rmtree, run_dir, ignore_errors=True)
        for key, result in (("a", {"params": {"k": 1.0}, "objective": 0.1}),
                            ("b", {"params": {"k": 2.0}, "objective": float("inf"), "error": "ERROR: k3 out of range"})):
            os.makedirs(os.path.join(run_dir, "runs", key))
            json.dump(result, open(os.path.join(run_dir, "runs", key, "result.json"), "w"))
        failed = calibration.failed_candidates(run_dir)
        self.assertEqual(failed, [{"params": {"k": 2.0}, "error": "ERROR: k3 out of range"}])


class ErrorLine(unittest.TestCase):
    def test_the_error_not_the_garbage_line_after_it(self):
        from clay_workflow.io.liggghts import error_line
        log = ("Setting up run\nERROR: model clay: cohesion too strong for types 1-1 (x.h:51)\n"
               " \t\ufffd\ufffdU (x.h:51)\n")
        self.assertEqual(error_line(log), "ERROR: model clay: cohesion too strong for types 1-1 (x.h:51)")
        self.assertEqual(error_line("calibrate: no fit\n"), "calibrate: no fit")
        self.assertEqual(error_line(""), "")

    def test_a_decks_own_error_before_the_unknown_command_that_stops_it(self):
        from clay_workflow.io.liggghts import error_line
        log = ("if \"${pressGain} <= 0\" then \"print 'ERROR: press: pressGain = ${pressGain}'\"\n"
               "ERROR: press: pressGain = 0.3 (the servo gain, -) must be in (0, 0.05]\n"
               "ERROR: Unknown command: press_gain_out_of_range (input.cpp:252)\n \t\ufffd (input.cpp:252)\n")
        self.assertEqual(error_line(log), "ERROR: press: pressGain = 0.3 (the servo gain, -) must be in (0, 0.05]")
        # a real unknown command (a typo in a deck) stays the error
        self.assertEqual(error_line("Setting up\nERROR: Unknown command: tiemstep 1e-5 (input.cpp:252)\n"),
                         "ERROR: Unknown command: tiemstep 1e-5 (input.cpp:252)")


class SegmentMerge(unittest.TestCase):
    def test_rows_in_step_order_and_the_boundary_row_once(self):
        header = "step,time_s,displacement_m,draft_N,vertical_N,lateral_N"
        with tempfile.TemporaryDirectory() as d:
            # written out of order; step 200 is printed by both segments
            open(os.path.join(d, "forces_from200.csv"), "w").write(
                header + "\n200,0.2,0.02,5,1,0\n300,0.3,0.03,6,1,0\n")
            open(os.path.join(d, "forces_from0.csv"), "w").write(
                header + "\n0,0,0,0,0,0\n100,0.1,0.01,4,1,0\n200,0.2,0.02,5,1,0\n")
            runner.merge_parts(d)
            with open(os.path.join(d, "forces.csv")) as f:
                lines = f.read().splitlines()
        self.assertEqual(lines[0], header)
        self.assertEqual([int(x.split(",")[0]) for x in lines[1:]], [0, 100, 200, 300])


class StudyOrder(unittest.TestCase):
    def test_cases_grouped_by_bin_the_fullest_bin_first(self):
        cases = [("cultivator", "soft-wet", 0), ("cultivator", "hard-dry", 0), ("chisel", "hard-dry", 0),
                 ("combined", "hardpan", 0), ("chisel", "hard-dry", 1), ("knife", "hard-dry", 1),
                 ("knife", "hard-dry", 0)]
        self.assertEqual(runner.by_bin(cases),
                         [("cultivator", "hard-dry", 0), ("chisel", "hard-dry", 0), ("knife", "hard-dry", 0),
                          ("chisel", "hard-dry", 1), ("knife", "hard-dry", 1),
                          ("cultivator", "soft-wet", 0), ("combined", "hardpan", 0)])


    def test_a_case_under_way_goes_first(self):
        cases = [("cultivator", "soft-wet", 0), ("chisel", "hard-dry", 0), ("knife", "hard-dry", 0)]
        with tempfile.TemporaryDirectory() as d:
            args = argparse.Namespace(out=d, seed=0)
            for name in ("knife-hard-dry", "chisel-hard-dry"):
                os.makedirs(os.path.join(d, "cases", name))
                open(os.path.join(d, "cases", name, "checkpoint.1000.restart"), "w").close()
            open(os.path.join(d, "cases", "chisel-hard-dry", "done"), "w").close()  # finished: not under way
            self.assertEqual(runner.study_order(args, cases),
                             [("knife", "hard-dry", 0), ("chisel", "hard-dry", 0), ("cultivator", "soft-wet", 0)])


class CaseBin(unittest.TestCase):
    def test_a_case_pulled_in_one_bin_is_not_taken_for_another(self):
        with tempfile.TemporaryDirectory() as d:
            runner.check_case_bin(d, "/x/bins/hard-dry-s0.5-seed1")  # a new case: nothing to check
            open(os.path.join(d, "bin.txt"), "w").write("/old/place/bins/hard-dry-s0.5\n")
            runner.check_case_bin(d, "/new/place/bins/hard-dry-s0.5/")  # the same bin, written another way
            with self.assertRaises(SystemExit) as e:
                runner.check_case_bin(d, "/new/place/bins/hard-dry-s0.5-seed1")
            self.assertIn("hard-dry-s0.5-seed1", str(e.exception))
            self.assertIn("another --out", str(e.exception))


def write_dump(path, points, radius, **scalars):
    """A legacy-VTK particle dump as LIGGGHTS' custom/vtk writes it (points, id, radius, and
    further per-particle scalars by name)."""
    n = len(points)
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 2.0\nsynthetic\nASCII\nDATASET POLYDATA\n")
        f.write(f"POINTS {n} float\n" + "".join(f"{x} {y} {z}\n" for x, y, z in points))
        f.write(f"VERTICES {n} {2 * n}\n" + "".join(f"1 {i}\n" for i in range(n)))
        f.write(f"POINT_DATA {n}\nSCALARS id float 1\nLOOKUP_TABLE default\n")
        f.write("".join(f"{i + 1}\n" for i in range(n)))
        f.write("SCALARS radius float 1\nLOOKUP_TABLE default\n" + f"{radius}\n" * n)
        for name, values in scalars.items():
            f.write(f"SCALARS {name} float 1\nLOOKUP_TABLE default\n" + "".join(f"{v}\n" for v in values))


# a segment's log as LIGGGHTS 3.8 writes it on 2 ranks: a set-up run, the segment's pull, a short
# closing run; the numbers are made up and tell the three apart
SEGMENT_LOG = """Loop time of 0.01 on 2 procs for 0 steps with 100 atoms

Pair  time (%) = 0.001 (10)
Loop time of 123.5 on 2 procs for 1000 steps with 100 atoms, finish time Mon Dec 21 05:30:35 2026


Pair  time (%) = 80.25 (65)
Neigh time (%) = 2.5 (2)
Comm  time (%) = 6.5 (5)
Outpt time (%) = 0.25 (0.2)
Modfy time (%) = 4 (3)
Other time (%) = 30 (24)

Nlocal:    50 ave 58 max 42 min
Histogram: 1 0 0 0 0 0 0 0 0 1
Nghost:    10 ave 10 max 10 min
Histogram: 2 0 0 0 0 0 0 0 0 0
Neighs:    200 ave 230 max 170 min
Histogram: 1 0 0 0 0 0 0 0 0 1

Total # of neighbors = 400
Ave neighs/atom = 4
Neighbor list builds = 12
Dangerous builds = 0
Loop time of 0.002 on 2 procs for 2 steps with 100 atoms

Pair  time (%) = 0.0015 (75)
"""


class SegmentCost(unittest.TestCase):
    def test_the_segments_pull_is_its_longest_run(self):
        with tempfile.TemporaryDirectory() as d:
            log = os.path.join(d, "log.lammps")
            open(log, "w").write(SEGMENT_LOG)
            for k in (1, 2):
                segment_cost.append_segment(d, log, 130.0 + k)
            self.assertIsNone(segment_cost.append_segment(d, os.path.join(d, "none.lammps"), 1.0))
            rows = segment_cost.read_segments(d)
        self.assertEqual([r["segment"] for r in rows], [1, 2])
        r = rows[1]
        self.assertEqual((r["steps"], r["wall_s"], r["loop_s"], r["pair_s"], r["modify_s"], r["other_s"]),
                         (1000, 132.0, 123.5, 80.25, 4, 30))
        self.assertEqual((r["nlocal_min"], r["nlocal_max"], r["neighs_min"], r["neighs_max"]), (42, 58, 170, 230))
        self.assertEqual((r["neighbors"], r["list_builds"]), (400, 12))

    def test_contacts_from_the_segments_last_dump(self):
        """Two segments of 1000 steps from step 500; dumps at steps 800 (segment 1), 1800 and 1900
        (segment 2: the later one counts). The 1900 dump: a chain of 5 spheres of 4 mm at 7.5 mm
        (4 contacts, 8/5 per sphere), the last two 6 mm from where they began (the moved: 1 contact
        each) and a sphere apart."""
        with tempfile.TemporaryDirectory() as d:
            log = os.path.join(d, "log.lammps")
            open(log, "w").write(SEGMENT_LOG)
            for _ in range(2):
                segment_cost.append_segment(d, log, 1.0)
            open(os.path.join(d, "pull_start.liggghts"), "w").write(
                "variable pullStartStep equal 500\nvariable pullDt equal 1e-05\n")
            chain = [(0.0075 * i, 0.0, 0.0) for i in range(5)] + [(1.0, 1.0, 1.0)]
            write_dump(os.path.join(d, "particles_800.vtk"), chain, 0.004, dsp=[0.0] * 6)
            write_dump(os.path.join(d, "particles_1800.vtk"), chain[:2], 0.004, dsp=[0.0] * 2)
            write_dump(os.path.join(d, "particles_1900.vtk"), chain, 0.004, dsp=[0, 0, 0, 0.006, 0.006, 0])
            rows = segment_cost.segment_table(d, moved_m=0.005)
        self.assertEqual([r.get("dump_pull_step") for r in rows], [300, 1400])
        self.assertAlmostEqual(rows[1]["contacts_per_sphere"], 8 / 6)
        self.assertEqual(rows[1]["moved"], 2)
        self.assertAlmostEqual(rows[1]["contacts_per_moved_sphere"], 1.5)
        self.assertEqual(rows[0]["moved"], 0)
        self.assertIsNone(rows[0]["contacts_per_moved_sphere"])


# a bin's log as the bin deck writes it: settling chunks each followed by their print, a press
# chunk, a single run (the lift-off) without a print, a last settling chunk
BIN_LOG = """soil bin: layer soil_top, radii 0.004-0.0045 m
Loop time of 10 on 2 procs for 100 steps with 50 atoms
soil-bin:settling-soil: kinetic energy per particle 1e-5 J (limit 1e-9 J)
Loop time of 12 on 2 procs for 100 steps with 50 atoms
soil-bin:settling-soil: kinetic energy per particle 1e-10 J (limit 1e-9 J)
Loop time of 30 on 2 procs for 100 steps with 50 atoms
soil-bin:compacting-soil: platen force 1 N of 2 N (3 kPa), top 0.3 m
soil-bin:compacting-soil: stopped at 3 kPa
Loop time of 7 on 2 procs for 50 steps with 50 atoms
Loop time of 4 on 2 procs for 100 steps with 50 atoms
soil-bin:demoulded: kinetic energy per particle 1e-10 J (limit 1e-9 J)
"""


class BinPhases(unittest.TestCase):
    def test_each_run_goes_to_the_phase_it_printed(self):
        rows = bin_phases.phases(BIN_LOG)
        self.assertEqual(rows, [("soil-bin:settling-soil", 2, 200, 22.0), ("soil-bin:compacting-soil", 2, 150, 37.0),
                                ("soil-bin:demoulded", 1, 100, 4.0)])

    def test_a_log_without_runs_has_no_phases(self):
        self.assertEqual(bin_phases.phases("soil bin: layer soil_top\n"), [])


class ReadDumpsFromThreads(unittest.TestCase):
    """The runner computes the metrics of finished cases side by side, in threads: the first
    reads of dumps in a fresh interpreter, from 8 threads at once, all succeed (reading
    through the 'vtk' package failed so: its attributes are filled in by the first import)."""

    def test_eight_threads_in_a_fresh_interpreter(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "particles_0.vtk")
            write_dump(path, [(0.01 * i, 0.0, 0.0) for i in range(5)], 0.004)
            code = ("import concurrent.futures, sys\n"
                    "from clay_workflow.io.vtk_io import read_particles\n"
                    "with concurrent.futures.ThreadPoolExecutor(8) as pool:\n"
                    "    print(sorted({len(p) for p, _ in pool.map(read_particles, [sys.argv[1]] * 8)}))\n")
            p = subprocess.run([sys.executable, "-c", code, path], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr[-500:])
        self.assertEqual(p.stdout.strip(), "[5]")


class DraftTrend(unittest.TestCase):
    def test_a_ramp_with_a_cosine(self):
        """A draft 1000 + 2000 x N (x in m, over 0.3 m) plus 100 cos(2 pi x / 0.03) N (whole periods,
        uncorrelated with x and with 1 over the window, so the fit sees the line alone): the trend
        rises 600 N across the window, over the mean 1300 N; about it the cosine's sd, 100/sqrt 2."""
        x = np.linspace(0.0, 0.3, 3001)
        d = 1000 + 2000 * x + 100 * np.cos(2 * np.pi * x / 0.03)
        drift, fluctuation = tillage.draft_trend(x, d)
        self.assertAlmostEqual(drift, 600 / 1300, delta=2e-3)
        self.assertAlmostEqual(fluctuation, 100 / math.sqrt(2) / 1300, delta=1e-3)
        self.assertGreater(d.std() / d.mean(), 2 * fluctuation)  # the CV counts the ramp

    def test_too_few_rows(self):
        self.assertTrue(all(math.isnan(v) for v in tillage.draft_trend(np.array([0.1, 0.2]), np.array([1.0, 2.0]))))


class DisturbedSection(unittest.TestCase):
    """A regular bed 0.1 x 0.2 x 0.1 m of 5 mm spheres: a 20 mm wide, 50 mm deep
    furrow under the tool's path moved 30 mm, the rest 1 mm. The disturbed
    cross-section is then 20 x 50 mm = 10 cm^2, the background 1 mm."""

    def test_a_known_furrow(self):
        r = 0.0025
        pts = [(0.0125 + 0.025 * i, -0.0975 + 0.005 * j, 0.0025 + 0.005 * k)
               for i in range(4) for j in range(40) for k in range(20)]
        # the furrow moved 30 mm down (so that it stays in the slab and below the
        # surface, where the solid fraction is counted), the rest 1 mm along x
        moved = [(x, y, z - 0.03) if abs(y) < 0.01 and z > 0.05 else (x + 0.001, y, z)
                 for x, y, z in pts]
        with tempfile.TemporaryDirectory() as d:
            write_dump(os.path.join(d, "particles_0.vtk"), pts, r)
            write_dump(os.path.join(d, "particles_100.vtk"), moved, r)
            # timing: the tool's tip is at -1 + step m, so only step 0 is before the slab
            area, sec = tillage.disturbed_section(d, 1.0, 0.02, 0.1, (0.0, 0.1), (0, -1.0, 1.0, 1.0), 0.05,
                                                  top_diameter=0.0085)
        self.assertAlmostEqual(sec["background_m"], 0.001, places=6)
        self.assertEqual(sec["far_field_rule"], "beyond 2.5 working widths")
        self.assertAlmostEqual(sec["threshold"], 0.5 * 0.0085, places=9)
        self.assertAlmostEqual(area, 0.02 * 0.05, delta=1e-6)
        self.assertEqual(sec["particles_not_in_reference"], 0)
        self.assertGreater(sec["path_displacement_m"], 10 * sec["background_m"])

    def test_a_furrow_in_a_bed_lifted_and_tilted_as_a_plate(self):
        """The same furrow in a bed the tool lifted 20 mm and tilted 0.1 rad about y (a
        bonded bed pivoting as a plate, as the hard-dry beds do): the bed's motion, fitted to
        the far field, is taken out, so the furrow's 10 cm^2 is found again. Threshold by the
        far field's raw displacement (about 20 mm, times 3) would find none of it."""
        r = 0.0025
        theta, lift = 0.1, 0.02
        c, s = math.cos(theta), math.sin(theta)
        pts = [(0.0125 + 0.025 * i, -0.0975 + 0.005 * j, 0.0025 + 0.005 * k)
               for i in range(4) for j in range(40) for k in range(20)]

        def plate(x, y, z):  # rotation about the line x = 0.05 m, z = 0 (along y), then the lift
            dx, dz = x - 0.05, z
            return (0.05 + c * dx + s * dz, y, -s * dx + c * dz + lift)

        moved = []
        for x, y, z in pts:
            X, Y, Z = plate(x, y, z)
            moved.append((X, Y, Z - 0.03) if abs(y) < 0.01 and z > 0.05 else (X, Y, Z))
        with tempfile.TemporaryDirectory() as d:
            write_dump(os.path.join(d, "particles_0.vtk"), pts, r)
            write_dump(os.path.join(d, "particles_100.vtk"), moved, r)
            area, sec = tillage.disturbed_section(d, 1.0, 0.02, 0.1, (0.0, 0.1), (0, -1.0, 1.0, 1.0), 0.05,
                                                  top_diameter=0.0085)
        self.assertGreater(sec["background_m"], 0.015)  # the far field moved with the plate
        self.assertLess(sec["far_field_scatter_m"], 1e-6)  # a rigid motion is affine: fitted exactly
        self.assertAlmostEqual(sec["threshold"], 0.5 * 0.0085, places=9)
        self.assertAlmostEqual(sec["bed_motion"]["rotation_rad"][1], s, places=6)
        self.assertAlmostEqual(area, 0.02 * 0.05, delta=1e-6)

    def test_the_outer_quarter_beside_a_wide_tool(self):
        """A tool 80 mm wide in the 200 mm bed: no sphere is 2.5 widths beside its path, so the
        far field is the outer quarter of each side (beyond 73 mm); the bed lifted whole by
        20 mm and the furrow under the tool moved 30 mm more: the lift is taken out, the
        furrow (40 x 50 mm) is found."""
        r = 0.0025
        pts = [(0.0125 + 0.025 * i, -0.0975 + 0.005 * j, 0.0025 + 0.005 * k)
               for i in range(4) for j in range(40) for k in range(20)]
        moved = [(x, y, z + 0.02 - (0.03 if abs(y) < 0.02 and z > 0.05 else 0.0)) for x, y, z in pts]
        with tempfile.TemporaryDirectory() as d:
            write_dump(os.path.join(d, "particles_0.vtk"), pts, r)
            write_dump(os.path.join(d, "particles_100.vtk"), moved, r)
            area, sec = tillage.disturbed_section(d, 1.0, 0.08, 0.1, (0.0, 0.1), (0, -1.0, 1.0, 1.0), 0.05,
                                                  top_diameter=0.0085)
        self.assertEqual(sec["far_field_rule"], "the outer quarter of each side")
        self.assertAlmostEqual(sec["background_m"], 0.02, places=6)
        self.assertAlmostEqual(sec["bed_motion"]["displacement_at_path_m"][2], 0.02, places=6)
        self.assertAlmostEqual(area, 0.04 * 0.05, delta=1e-6)

    def test_no_far_field_beside_a_tool_as_wide_as_the_bin(self):
        """A tool 160 mm wide in the 200 mm bed: even the outer quarter is inside its half width
        and a top diameter, so the far field is not measured (NaN, not 0), nothing is taken out
        and the threshold is half a top diameter."""
        r = 0.0025
        pts = [(0.0125 + 0.025 * i, -0.0975 + 0.005 * j, 0.0025 + 0.005 * k)
               for i in range(4) for j in range(40) for k in range(20)]
        moved = [(x + 0.001, y, z) for x, y, z in pts]
        with tempfile.TemporaryDirectory() as d:
            write_dump(os.path.join(d, "particles_0.vtk"), pts, r)
            write_dump(os.path.join(d, "particles_100.vtk"), moved, r)
            area, sec = tillage.disturbed_section(d, 1.0, 0.16, 0.1, (0.0, 0.1), (0, -1.0, 1.0, 1.0), 0.05,
                                                  top_diameter=0.0085)
        self.assertTrue(sec["far_field_rule"].startswith("none"))
        self.assertTrue(math.isnan(sec["background_m"]))
        self.assertTrue(math.isnan(sec["far_field_scatter_m"]))
        self.assertIsNone(sec["bed_motion"])
        self.assertAlmostEqual(sec["threshold"], 0.5 * 0.0085, places=9)
        self.assertEqual(area, 0.0)


class BedLift(unittest.TestCase):
    """A bed 0.4 m long, 0.2 m wide and ten layers of 5 mm spheres high on the floor (z = 0),
    whose front half the tool pried up as a plate hinged at x = 0.2 m: every sphere there rose
    by 0.1 (0.2 - x) m, the rear half stayed. Per 100 mm band: 80 spheres on the floor in the
    bin as built; none left on it in the front half (every rise > 0.5 mm), all in the rear; the
    floor spheres and the top beside the path rose by the plate's median, 15 mm and 5 mm."""

    def bed(self):
        r = 0.005
        pts = np.array([(0.0125 + 0.025 * i, 0.005 + 0.01 * j, r + 0.01 * k)
                        for i in range(16) for j in range(20) for k in range(10)])
        lifted = pts.copy()
        front = pts[:, 0] < 0.2
        lifted[front, 2] += 0.1 * (0.2 - pts[front, 0])
        return r, pts, lifted

    def test_a_front_half_pried_up_as_a_plate(self):
        from clay_workflow.tillage import bed_lift
        r, pts, lifted = self.bed()
        ids = np.arange(1, len(pts) + 1)
        rows = bed_lift.lift((ids, np.full(len(pts), r), pts), (ids, lifted))
        self.assertEqual([round(x, 6) for x, *_ in rows], [0.0, 0.1, 0.2, 0.3])
        self.assertEqual([(n0, n1) for _, n0, n1, _, _ in rows], [(80, 0), (80, 0), (80, 80), (80, 80)])
        for (_, _, _, floor, top), rise in zip(rows, (0.015, 0.005, 0.0, 0.0)):
            self.assertAlmostEqual(floor, rise, places=9)
            self.assertAlmostEqual(top, rise, places=9)

    def test_the_table_of_a_case_folder(self):
        """From a case folder as the runner leaves it: bin.txt naming the bin, its packing dump,
        the pull's last particle dump; a sphere the dump lost is left out, not counted as lifted."""
        from clay_workflow.tillage import bed_lift
        r, pts, lifted = self.bed()
        with tempfile.TemporaryDirectory() as d:
            b = os.path.join(d, "bins", "b")
            c = os.path.join(d, "cases", "c")
            os.makedirs(b)
            os.makedirs(c)
            with open(os.path.join(b, "packing.txt.dump"), "w") as f:
                f.write(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{len(pts)}\nITEM: BOX BOUNDS ff ff ff\n"
                        "0 1\n0 1\n0 1\nITEM: ATOMS id radius x y z \n")
                f.write("".join(f"{i + 1} {r} {x} {y} {z}\n" for i, (x, y, z) in enumerate(pts)))
            open(os.path.join(c, "bin.txt"), "w").write(b + "\n")
            # the dump lost the bed's last column (x = 387.5 mm, y = 195 mm): its floor sphere too
            write_dump(os.path.join(c, "particles_100.vtk"), lifted[:-10], r)
            lines = bed_lift.table(c)
            self.assertIn("| 0-100 | 80 | 0 | 15.0 | 15.0 |", lines)
            self.assertIn("| 300-400 | 79 | 79 | 0.0 | 0.0 |", lines)
            self.assertIn("particles_100.vtk", lines[1])
            os.remove(os.path.join(c, "bin.txt"))
            with self.assertRaises(FileNotFoundError) as e:
                bed_lift.table(c)
            self.assertIn("bin.txt", str(e.exception))
        with self.assertRaises(ValueError) as e:
            bed_lift.lift((np.array([1]), np.array([r]), pts[:1]), (np.array([1]), pts[:1]), band=0.0)
        self.assertIn("band = 0.0 m", str(e.exception))


if __name__ == "__main__":
    unittest.main(verbosity=2)
