"""The pair virial: the mechanical pressure of a uniform fluid is its EOS pressure, with newton on
(virial from sum f.r over owned and ghost atoms) and off (tallied per pair) alike.

vdW: the cohesion 2a m_i m_j grad w_H contributes -a rho^2 to the virial pressure, exactly the
cohesive pressure of Eq. (12).  Appendix model: the extra attraction -s/h^2 m_i m_j w_H r_ij of
Eq. (A4) is not part of p = rho^2 - A; its virial pressure is
  (1/2A) sum_pairs r.f = -(s / 4h^2) rho^2 int w_H r^2 dA = -(5/112) s (H/h)^2 rho^2,
with int w r^2 dA = 5 H^2 / 28 for Lucy's 2d kernel."""
import pytest

from conftest import commands, new_lammps, system

UNIFORM = """
region          all block 0 40 0 40 -0.5 0.5 units box
delete_atoms    region all
create_atoms    1 region all
fix             int all spam/rk4 temp 1.5
compute         spam all spam/atom
compute         eos all reduce ave c_spam[3]
compute         rho all reduce ave c_spam[1]
compute         pvir all pressure NULL virial
thermo_style    custom step c_pvir c_eos c_rho
run             0
"""


def uniform_pressures(newton, coeff):
    from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR
    lmp = new_lammps()
    commands(lmp, system(newton=newton, h=3.0, H=6.0, coeff=coeff) + UNIFORM)
    return [lmp.extract_compute(name, LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR) for name in ("pvir", "eos", "rho")]


@pytest.mark.parametrize("coeff,s", [("eos vdw a 2.0 b 0.5 kB 1.0", 0.0), ("eos quadratic A 0.5 s 1.0", 1.0)])
def test_virial_pressure_of_uniform_lattice_is_eos_pressure(coeff, s):
    virial_on, eos, rho = uniform_pressures("on", coeff)
    virial_off, _, _ = uniform_pressures("off", coeff)
    expected = eos - 5.0 / 112.0 * s * (6.0 / 3.0) ** 2 * rho ** 2
    assert abs(expected) > 0.3
    # the lattice sums differ from the continuum integrals by ~0.2 % at h/a = 3 (see test_gradients)
    assert virial_on == pytest.approx(expected, rel=1e-2)
    assert virial_off == pytest.approx(virial_on, rel=1e-10)
