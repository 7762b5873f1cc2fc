"""The SPC engine against R qcc's figures for Montgomery's piston rings (../shared/data/spc/expected.md)."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from backend.spc import (Subgroups, capability, estimate_xbar_r, ewma_chart, imr_chart, xbar_r_chart,
                         xbar_s_chart)
from backend.spc.constants import c4, d2, d3
from tests.conftest import SHARED

DATA = SHARED / "data" / "spc"
DROPPED = {9, 10, 30, 35, 45, 64, 65, 74, 75, 85, 99, 100}


def sig5(value, reference) -> bool:
    """Equal to 5 significant digits: within half a unit of the reference's 5th digit."""
    if reference == 0:
        return abs(value) < 1e-12
    unit = 10 ** (math.floor(math.log10(abs(reference))) - 4)
    return abs(value - reference) <= unit / 2


def close(value, reference, digits):
    return abs(value - reference) <= 0.5 * 10**-digits


@pytest.fixture(scope="module")
def rings():
    with open(DATA / "pistonrings.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    return {"diameter": np.array([float(r["diameter"]) for r in rows]),
            "sample": np.array([int(r["sample"]) for r in rows]),
            "index": np.array([int(r["index"]) for r in rows]),
            "trial": np.array([r["trial"] == "TRUE" for r in rows])}


def phase1(rings, drop=()):
    keep = rings["trial"] & ~np.isin(rings["index"], list(drop))
    return Subgroups.by_label(rings["diameter"][keep], rings["sample"][keep])


def test_constants_match_the_tables():
    assert [d2(n) for n in (2, 3, 4, 5, 10, 25)] == [1.128, 1.693, 2.059, 2.326, 3.078, 3.931]
    assert sig5(d3(2), math.sqrt(2 - 4 / math.pi)) and sig5(d3(5), 0.8640855)
    assert sig5(c4(5), 0.9399856) and sig5(c4(2), math.sqrt(2 / math.pi))


def test_xbar_r_phase_one(rings):
    chart = xbar_r_chart(phase1(rings))
    assert len(chart.points) == 25 and set(chart.sizes) == {5}
    assert sig5(chart.center, 74.00118) and sig5(chart.sigma, 0.009785039)
    assert sig5(chart.lcl[0], 73.98805) and sig5(chart.ucl[0], 74.01430)
    assert chart.violations == {}
    assert sig5(chart.dispersion_center, 0.02276) and chart.dispersion_lcl[0] == 0
    assert sig5(chart.dispersion_ucl[0], 0.04812533)


def test_xbar_two_sigma_flags_samples_1_and_14(rings):
    chart = xbar_r_chart(phase1(rings), nsigmas=2)
    assert sig5(chart.lcl[0], 73.99242) and sig5(chart.ucl[0], 74.00993)
    assert chart.violations[1] == [0, 13]
    assert chart.points[0] > chart.ucl[0] and chart.points[13] < chart.lcl[13]


def test_s_chart_phase_one(rings):
    chart = xbar_s_chart(phase1(rings))
    assert sig5(chart.center, 74.00118) and sig5(chart.sigma, 0.009829977)
    assert sig5(chart.dispersion_center, 0.009240037) and sig5(chart.dispersion_ucl[0], 0.019302416)
    assert chart.dispersion_lcl[0] == 0


def test_unequal_sample_sizes(rings):
    groups = phase1(rings, DROPPED)
    assert list(groups.sizes[:3]) == [5, 3, 5]
    xr = xbar_r_chart(groups)
    assert sig5(xr.center, 74.00075) and sig5(xr.sigma, 0.009856701)
    for i, (lo, hi) in enumerate([(73.98753, 74.01398), (73.98368, 74.01782), (73.98753, 74.01398)]):
        assert sig5(xr.lcl[i], lo) and sig5(xr.ucl[i], hi)
    assert xr.violations == {}
    assert sig5(xr.dispersion_center, 0.02230088)
    assert all(sig5(u, e) for u, e in zip(xr.dispersion_ucl[:3], (0.04785198, 0.04857007, 0.04785198)))
    two = xbar_r_chart(groups, nsigmas=2)
    for i, (lo, hi) in enumerate([(73.99194, 74.00957), (73.98937, 74.01213), (73.99194, 74.00957)]):
        assert sig5(two.lcl[i], lo) and sig5(two.ucl[i], hi)
    assert two.violations[1] == [0, 13]
    xs = xbar_s_chart(groups)
    assert sig5(xs.sigma, 0.009930923) and sig5(xs.dispersion_center, 0.00938731)
    assert all(sig5(u, e) for u, e in zip(xs.dispersion_ucl[:3], (0.01955302, 0.02318885, 0.01955302)))


def test_phase_two_against_frozen_limits(rings):
    limits = estimate_xbar_r(phase1(rings))
    everything = Subgroups.by_label(rings["diameter"], rings["sample"])
    chart = xbar_r_chart(everything, limits)
    assert chart.limits == limits and len(chart.points) == 40
    assert chart.violations[1] == [36, 37, 38]  # samples 37-39 above the UCL


# qcc's capability tables, printed to 3-4 decimals (value, 2.5 %, 97.5 %)
CAPABILITY = [
    (73.95, 74.05, None, 3, {"cp": (1.703, 1.491, 1.915), "cpl": (1.743, 1.555, 1.932), "cpu": (1.663, 1.483, 1.844),
                             "cpk": (1.663, 1.448, 1.878), "cpm": (1.691, 1.480, 1.902)}),
    (73.95, 74.05, 74.02, 4, {"cpm": (0.7856, 0.6556, 0.9154)}),
    (73.99, 74.01, None, 4, {"cp": (0.3407, 0.2983, 0.3830), "cpl": (0.3807, 0.3176, 0.4439),
                             "cpu": (0.3006, 0.2424, 0.3588), "cpk": (0.3006, 0.2312, 0.3700),
                             "cpm": (0.3382, 0.2960, 0.3804)}),
    (73.99, 74.10, 74.045, 4, {"cp": (1.8736, 1.6406, 2.1063), "cpl": (0.3807, 0.3176, 0.4439),
                               "cpu": (3.3665, 3.0115, 3.7215), "cpk": (0.3807, 0.3055, 0.4559),
                               "cpm": (0.4083, 0.3377, 0.4788)}),
]


@pytest.mark.parametrize("lsl,usl,target,digits,expected", CAPABILITY)
def test_capability_matches_qcc(rings, lsl, usl, target, digits, expected):
    chart = xbar_r_chart(phase1(rings))
    values = rings["diameter"][rings["trial"]]
    cap = capability(values, lsl, usl, chart.sigma, center=chart.center, target=target)
    assert cap["n"] == 125
    for name, (value, lo, hi) in expected.items():
        got = cap[name]
        assert close(got["value"], value, digits), (name, got)
        assert close(got["ci"][0], lo, digits) and close(got["ci"][1], hi, digits), (name, got)


def test_capability_fractions_out_of_spec(rings):
    chart = xbar_r_chart(phase1(rings))
    values = rings["diameter"][rings["trial"]]
    cap = capability(values, 73.99, 74.01, chart.sigma, center=chart.center)
    assert close(cap["observed_below"], 0.12, 2) and close(cap["observed_above"], 0.16, 2)
    assert close(cap["expected_below"], 0.13, 2) and close(cap["expected_above"], 0.18, 2)
    assert cap["normality"]["p_value"] > 0.05  # the rings are normal enough for these figures to mean something


def test_pp_uses_the_overall_sd(rings):
    values = rings["diameter"][rings["trial"]]
    cap = capability(values, 73.95, 74.05, 0.009785039)
    sd = np.std(values, ddof=1)
    assert cap["pp"]["value"] == pytest.approx(0.1 / (6 * sd), rel=1e-12)
    assert cap["ppk"]["value"] == pytest.approx(min(74.05 - values.mean(), values.mean() - 73.95) / (3 * sd), rel=1e-12)


def test_individuals_chart_by_hand():
    x = np.array([10.0, 12.0, 11.0, 13.0, 12.0])
    chart = imr_chart(x)
    mr_bar = np.mean([2, 1, 2, 1])
    assert chart.center == 11.6 and chart.sigma == pytest.approx(mr_bar / 1.128)
    assert chart.ucl[0] == pytest.approx(11.6 + 3 * mr_bar / 1.128)
    assert chart.dispersion_ucl[0] == pytest.approx(mr_bar * (1 + 3 * d3(2) / 1.128))  # D4 = 3.267
    assert math.isnan(chart.dispersion[0])


def test_ewma_limits_widen_to_their_asymptote():
    limits = imr_chart(np.arange(20.0) % 3).limits
    chart = ewma_chart(np.full(200, limits.center), np.ones(200), limits, lam=0.2)
    half = chart.ucl - chart.center
    assert half[0] == pytest.approx(3 * limits.sigma * 0.2)  # first point: lam * sigma
    assert half[-1] == pytest.approx(3 * limits.sigma * math.sqrt(0.2 / 1.8))
    assert np.all(np.diff(half) >= 0) and chart.violations == {}
