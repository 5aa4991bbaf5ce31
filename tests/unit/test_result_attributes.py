"""Attributes of results files: Conventions, long_name, kinds and descriptions of signals of
composed models, parameter and input descriptions from the model, a `.nc` suffix."""
from __future__ import annotations

from pathlib import Path

import h5py
import pytest

from bgc.results import CONVENTIONS, read_results
from bgc.simulate import simulate

ROOT = Path(__file__).resolve().parents[2]
COMPOSED = ROOT / "models" / "braking" / "abs_quarter_car_lib_mu_stop.yaml"
BUMP = ROOT / "models" / "quarter_car_bump.yaml"


@pytest.fixture(scope="module")
def composed(tmp_path_factory):
    out = tmp_path_factory.mktemp("attrs") / "abs.nc"   # a .nc name is a results file like any other
    _, path = simulate(COMPOSED, t_end=0.05, output=out)
    assert path == out
    return path


def test_conventions_is_the_bgc_layout_not_cf(composed):
    with h5py.File(composed, "r") as f:
        conventions = f.attrs["Conventions"]
    assert conventions == CONVENTIONS == "bgc-results-1"
    assert "Conventions" not in read_results(composed).provenance  # layout, not provenance


def test_every_signal_has_a_long_name_that_is_its_description(composed):
    with h5py.File(composed, "r") as f:
        for name, d in f.items():
            if name == "time" or not isinstance(d, h5py.Dataset) or "bgc_name" not in d.attrs:
                continue
            desc = d.attrs["description"]
            assert d.attrs["long_name"] == (desc or d.attrs["bgc_name"]), name
            assert desc, f"{name} has no description"


def test_signals_of_instances_are_described_by_their_own_definition(composed):
    s = {x.name: x for x in read_results(composed).signals}
    # a signal block of the wheel submodel: not "flow of  'front'"
    assert s["front.slip"].kind == "signal"
    assert s["front.slip"].description == "longitudinal slip (positive when braking), Eq. 6.1/6.72"
    assert s["car.F_z"].description == "static normal load on the wheel"
    # a port variable of a two-port field inside an instance
    assert s["front.tyre.v.f"].kind == "flow"
    assert s["front.tyre.v.f"].description.startswith("flow of RF 'front.tyre' at port v: tyre-road contact")
    assert s["car.body.f"].description.startswith("flow of I 'car.body': quarter-car mass")
    assert s["x_stop"].kind == "discrete" and s["x_stop"].description == "stopping distance"
    for x in s.values():
        assert "  " not in x.description and "''" not in x.description, x


def test_parameter_descriptions_are_carried_over(composed):
    r = read_results(composed)
    assert r.descriptions["mu_s"] == "surface friction factor: scales the whole tyre friction curve"
    assert r.descriptions["front.r_w"] == "rolling radius"   # a submodel's parameter, by its flat name
    with h5py.File(composed, "r") as f:
        assert f["parameters"]["ecu.tau_max"].attrs["long_name"] == "full brake torque"


def test_input_descriptions_are_carried_over(tmp_path):
    result, path = simulate(BUMP, t_end=0.01, output=tmp_path / "bump.h5")
    text = "vertical velocity of the road under the tyre"
    assert result.signal("v_road").description == text and result.signal("v_road").kind == "input"
    back = read_results(path)
    assert back.descriptions["v_road"] == text
    assert set(back.inputs) == {"v_road"}   # the description attribute is not read as an input
    assert back == result


def test_xarray_opens_a_nc_results_file_with_labels(composed):
    xr = pytest.importorskip("xarray")
    pytest.importorskip("h5netcdf")
    with xr.open_dataset(composed, engine="h5netcdf") as ds:
        assert ds.attrs["Conventions"] == "bgc-results-1"
        assert ds["front.mu"].attrs["long_name"] == "tyre-road friction coefficient, Eq. 6.4"
