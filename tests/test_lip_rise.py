"""The lip on synthetic profiles with known edges: the band cases the derivative alone gets wrong, and when a step is clear enough for a lip."""

import numpy as np
import pytest
from scipy.special import ndtr

from workers.vision.lip import STEP_MM, _clear_step, _fit_height, _rise_model, _step_edges, _wider_curve, black_level

BLUR_MM = 0.9


def blurred_steps(z, edges_and_heights, well=4.0, blur=BLUR_MM, noise=0.0, seed=0):
    y = np.full_like(z, well)
    for edge, height in edges_and_heights:
        y = y + height * ndtr((z - edge) / blur)
    return y + np.random.default_rng(seed).normal(0.0, noise, z.shape)


def steepest(z, y):
    return float(z[np.argmax(np.gradient(y))])


@pytest.mark.parametrize("noise", [0.0, 0.5])
def test_a_dark_narrow_band_hides_the_edge_at_the_foot_of_the_rise(noise):
    # arch edge at 800 mm: well 4 -> band 26 grey levels, then the brighter panel 3 mm higher
    z = np.arange(780.0, 830.0, STEP_MM)
    y = blurred_steps(z, [(800.0, 22.0), (803.0, 55.0)], noise=noise)
    assert abs(steepest(z, y) - 803.0) < 0.5  # what a derivative peak would measure
    rise = _rise_model(z, y, steepest(z, y), BLUR_MM, hidden=True)
    assert rise.edge_hidden
    assert rise.z_edge == pytest.approx(800.0, abs=0.2)
    assert rise.band_gap_mm == pytest.approx(3.0, abs=0.3)


def test_a_bright_band_above_a_clear_edge_is_modelled_not_taken_for_the_edge():
    z = np.arange(780.0, 830.0, STEP_MM)
    y = blurred_steps(z, [(800.0, 20.0), (805.8, -12.0)], noise=0.3)
    assert not _rise_model(z, y, steepest(z, y), BLUR_MM, hidden=True).edge_hidden
    rise = _rise_model(z, y, steepest(z, y), BLUR_MM, hidden=False)
    assert not rise.edge_hidden
    assert rise.z_edge == pytest.approx(800.0, abs=0.2)
    assert rise.band_gap_mm == pytest.approx(5.8, abs=0.3)


def test_one_soft_step_stays_one_step():
    # a rolled lip softer than the rim's edge is not two steps
    z = np.arange(780.0, 830.0, STEP_MM)
    y = blurred_steps(z, [(800.0, 150.0)], blur=2.0 * BLUR_MM, noise=0.5)
    for hidden in (True, False):
        rise = _rise_model(z, y, steepest(z, y), BLUR_MM, hidden=hidden)
        assert rise.band_gap_mm is None
        assert not rise.edge_hidden


def test_per_line_step_fit_finds_each_line_edge():
    offsets = np.arange(-4.0, 9.0, STEP_MM)
    true_offsets = np.linspace(-0.6, 0.6, 25)
    profiles = np.stack([
        blurred_steps(offsets, [(t, 20.0), (t + 5.8, -12.0)], noise=0.0) for t in true_offsets
    ])
    found, heights = _step_edges(offsets, profiles, 5.8, BLUR_MM, 0.8)
    np.testing.assert_allclose(found, true_offsets, atol=0.02)
    np.testing.assert_allclose(heights, 20.0, atol=0.5)


def test_lip_followed_on_a_low_body_does_not_slide_to_the_band_top():
    # a frame of the 120-step height series (body 19.3 mm low) whose short first curve once
    # extrapolated onto the lip band's top 5 mm higher, and was measured +5.1 mm off
    from sim.catalog import MODELS, default_station
    from sim.render import render_frame
    from sim.series import _noise_seed, series_car, series_offsets, shift_body
    from workers.vision.pipeline import measure_frame, prepare_camera

    camera = default_station().cameras["FL"]
    model = MODELS["A"]
    car = shift_body(series_car(model, "FL", camera, seed=0), float(series_offsets(120, 40.0)[2]))
    image, truth = render_frame(camera, model, car, np.random.default_rng(_noise_seed(0, "FL", "A", 2)))
    result = measure_frame(image, prepare_camera(camera), model, "FL")
    assert result.ok, result.reason
    assert abs(result.arch_height_raw_mm - truth["arch_height_mm"]) < 0.3


def _line_edges(dx, z, noise=0.1, seed=0):
    return z + np.random.default_rng(seed).normal(0.0, noise, dx.shape)


def test_the_wider_span_is_taken_where_the_arch_stays_a_parabola():
    dx = np.arange(-85.0, 85.01, 0.75)
    z = _line_edges(dx, 800.0 - 0.002 * dx**2)
    narrow = np.abs(dx) <= 55.0
    height, residual, _, _ = _fit_height(dx[narrow], z[narrow])
    wide = _wider_curve(dx[narrow], z[narrow], height, residual, dx[~narrow], z[~narrow])
    assert wide is not None
    assert wide[0] == pytest.approx(800.0, abs=0.05)
    assert wide[1][:, 0].max() > 80.0  # it holds on the outer lines too


def test_the_narrow_span_stands_where_the_arch_bends_away_further_out():
    dx = np.arange(-85.0, 85.01, 0.75)
    # a flat-topped arch: a parabola to +-55 mm, then falling away into its corners
    z = _line_edges(dx, 800.0 - 0.002 * dx**2 - 0.01 * np.clip(np.abs(dx) - 55.0, 0.0, None) ** 2)
    narrow = np.abs(dx) <= 55.0
    height, residual, _, _ = _fit_height(dx[narrow], z[narrow])
    assert _wider_curve(dx[narrow], z[narrow], height, residual, dx[~narrow], z[~narrow]) is None


def test_the_frames_black_is_its_darkest_block():
    grey = np.full((1536, 2048), 60, np.uint8)
    grey[400:440, 900:940] = 20  # 40 px: holds at least one whole 16-px block
    grey[100, 100] = 0  # one dead pixel is not the frame's black
    assert black_level(grey) == pytest.approx(20.0, abs=0.5)


def test_a_lips_ratio_is_taken_above_the_frames_black():
    # a black car under dust: a 13-level step on a well at 68, the frame's black at 58
    assert not _clear_step(68.0, 81.0, 0.0)
    assert _clear_step(68.0, 81.0, 58.0)
    # the same step on a bright well is no lip, whatever the black
    assert not _clear_step(168.0, 181.0, 58.0)


def test_a_faint_step_counts_only_where_it_is_sharp():
    dark, bright, black = 16.3, 21.4, 12.0  # 5 levels, 1.6 times the well above black
    assert not _clear_step(dark, bright, black)
    assert _clear_step(dark, bright, black, sharp_edge=True)
    assert not _clear_step(dark, dark + 3.5, black, sharp_edge=True)  # fainter than any lip
    steps = _clear_step(np.array([dark, dark]), np.array([bright, bright]), black, np.array([True, False]))
    assert steps.tolist() == [True, False]
