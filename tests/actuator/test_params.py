"""Table 3.1 loading and the equilibrium."""

import pytest

from camless.actuator.equilibrium import OperatingPointError, equilibrium, x_peq_range
from camless.actuator.params import InnerLoop, TableError, load_table_3_1


def test_table_3_1_values(repo):
    p = load_table_3_1(repo / "data/actuator/table_3_1.csv")
    assert p.m_p == 0.120 and p.k_p == 20e3 and p.A_c == 44.18e-6 and p.beta == 1200e6
    assert p.k_vcm == 9.79 and p.rho == 833 and p.W == 5e-4 and p.F_pre == 75


def test_equilibrium_pressure(repo):
    p = load_table_3_1(repo / "data/actuator/table_3_1.csv")
    eq = equilibrium(p, InnerLoop(k_st=100.0, x_peq=2e-3))
    assert eq.p_ceq == pytest.approx((20e3 * 2e-3 + 75) / 44.18e-6, rel=1e-15)
    assert eq.p_ceq == pytest.approx(2.603e6, rel=1e-3)  # docs/design.md: about 2.6 MPa
    assert eq.p_seq + eq.p_req == pytest.approx(p.p_s - p.p_r, rel=1e-15)
    lo, hi = x_peq_range(p)
    assert lo == 0.0 and hi == pytest.approx(3.98e-3, abs=1e-5)


@pytest.mark.parametrize("x_peq", [4.0e-3, 6e-3])
def test_infeasible_equilibrium(repo, x_peq):
    p = load_table_3_1(repo / "data/actuator/table_3_1.csv")
    with pytest.raises(OperatingPointError, match="feasible x_peq"):
        equilibrium(p, InnerLoop(k_st=100.0, x_peq=x_peq))


@pytest.mark.parametrize("bad", [dict(k_st=0.0, x_peq=2e-3), dict(k_st=100.0, x_peq=-1e-3)])
def test_inner_loop_rejects_nonpositive(bad):
    with pytest.raises(ValueError):
        InnerLoop(**bad)


def _table(tmp_path, repo, edit):
    text = (repo / "data/actuator/table_3_1.csv").read_text()
    path = tmp_path / "t.csv"
    path.write_text(edit(text))
    return path


@pytest.mark.parametrize(("edit", "match"), [
    (lambda t: t.replace("m_p,0.120,kg", "m_p,abc,kg"), "value of m_p is not a number"),
    (lambda t: t.replace("k_p,20e3,N/m", "k_p,20e3,kN/m"), "k_p has unit 'kN/m'"),
    (lambda t: t.replace("rho,833,kg/m^3,oil density\n", ""), "missing symbol"),
    (lambda t: t + "m_p,0.1,kg,again\n", "appears twice"),
    (lambda t: t + "zeta,1,1,unknown\n", "unknown symbol 'zeta'"),
    (lambda t: t.replace("b_p,7.5,", "b_p,-7.5,"), "b_p must be a positive"),
    (lambda t: t.replace("p_r,0.1e6", "p_r,9e6"), "must be below supply pressure"),
    (lambda t: t.replace("symbol,value,unit", "sym,val,u"), "header must contain"),
])
def test_bad_table_names_file_and_problem(tmp_path, repo, edit, match):
    path = _table(tmp_path, repo, edit)
    with pytest.raises(TableError, match=match) as info:
        load_table_3_1(path)
    assert str(path) in str(info.value)
