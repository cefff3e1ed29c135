"""Slider-crank geometry (2.1)-(2.4) against closed forms and finite differences."""

import numpy as np
import pytest

from camless.engine.geometry import (
    EngineGeometry,
    cylinder_volume,
    cylinder_volume_rate,
    piston_position,
    piston_velocity,
    wall_area,
)


@pytest.fixture
def geom(model):
    return model.geometry


def test_table_2_1_geometry(geom):
    assert geom.bore_m == pytest.approx(0.086)
    assert geom.conrod_m == pytest.approx(0.146)
    # stroke from V_d = 0.499 L and B = 86 mm
    assert geom.stroke_m == pytest.approx(0.499e-3 / (np.pi * 0.043**2), rel=1e-12)


def test_volume_at_dead_centres(geom):
    vc = geom.displacement_m3 / (geom.compression_ratio - 1)
    assert cylinder_volume(0.0, geom) == pytest.approx(vc, rel=1e-12)
    assert cylinder_volume(180.0, geom) == pytest.approx(vc + geom.displacement_m3, rel=1e-12)
    assert cylinder_volume(-360.0, geom) == pytest.approx(vc, rel=1e-12)
    # compression ratio recovered
    ratio = cylinder_volume(180.0, geom) / cylinder_volume(0.0, geom)
    assert ratio == pytest.approx(geom.compression_ratio, rel=1e-12)


def test_position_at_90_degrees(geom):
    a, l = geom.crank_radius_m, geom.conrod_m
    assert piston_position(90.0, geom) == pytest.approx(l + a - np.sqrt(l * l - a * a))


@pytest.mark.parametrize("speed", [900.0, 1500.0])
def test_rates_are_derivatives(geom, speed):
    theta = np.linspace(-200, 520, 73)
    dth = 1e-4
    dt = dth / (6.0 * speed)
    fd_s = (piston_position(theta + dth, geom) - piston_position(theta - dth, geom)) / (2 * dt)
    fd_v = (cylinder_volume(theta + dth, geom) - cylinder_volume(theta - dth, geom)) / (2 * dt)
    np.testing.assert_allclose(piston_velocity(theta, geom, speed), fd_s, rtol=1e-6, atol=1e-8)
    np.testing.assert_allclose(cylinder_volume_rate(theta, geom, speed), fd_v, rtol=1e-6,
                               atol=1e-10)


def test_wall_area_includes_liner(geom):
    ap = np.pi * geom.bore_m**2 / 4
    h_clear = geom.clearance_volume_m3 / ap
    assert wall_area(0.0, geom) == pytest.approx(2 * ap + np.pi * geom.bore_m * h_clear)
    assert wall_area(180.0, geom) == pytest.approx(
        2 * ap + np.pi * geom.bore_m * (h_clear + geom.stroke_m))


def test_invalid_geometry_rejected():
    with pytest.raises(ValueError, match="bore_m"):
        EngineGeometry(-0.086, 0.146, 0.499e-3, 9.8)
    with pytest.raises(ValueError, match="compression_ratio"):
        EngineGeometry(0.086, 0.146, 0.499e-3, 1.0)
