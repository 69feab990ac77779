/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: the SPAM package developers
   Classical 4th-order Runge-Kutta integration of x, v and esph = m u
------------------------------------------------------------------------- */

#include "fix_spam_rk4.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "integrate.h"
#include "kspace.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_spam_vdw.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// post_force fixes that are stateless functions of the current state,
// so that applying them in every RK4 stage keeps their meaning
const char *const STAGE_FIX_STYLES[] = {
    "addforce",   "addtorque",     "aveforce",    "enforce2d",   "gravity",
    "lineforce",  "planeforce",    "setforce",    "viscous",     "wall/harmonic",
    "wall/lj93",  "wall/lj126",    "wall/lj1043", "wall/morse"};

// the global vector, f_ID[1] ... f_ID[7]; L_x and L_y were appended for 3d
enum { VEC_KINETIC, VEC_INTERNAL, VEC_TOTAL, VEC_LZ, VEC_TEMP, VEC_LX, VEC_LY, NVECTOR };

// a value of the thermostat keyword: a number or an equal-style variable v_name
bool is_value(const char *word)
{
  return utils::strmatch(word, "^v_") || utils::is_double(word);
}

constexpr bigint TIMESTEP_CHECK = 10;    // steps between checks of the stable time step
constexpr double NO_LIMIT = 1.0e300;

bool is_stage_fix(const Fix *fix, LAMMPS *lmp)
{
  const std::string style = utils::strip_style_suffix(fix->style, lmp);
  for (const char *name : STAGE_FIX_STYLES)
    if (style == name) return true;
  return false;
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixSPAMRK4::FixSPAMRK4(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pair(nullptr), x0(nullptr), v0(nullptr), e0(nullptr), xsum(nullptr),
    vsum(nullptr), esum(nullptr)
{
  time_integrate = 1;
  restart_global = 1;
  force_reneighbor = 1;
  next_reneighbor = -1;
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extvector = -1;    // per-entry: see extlist
  extlist = new int[NVECTOR];
  for (int k = 0; k < NVECTOR; k++) extlist[k] = (k == VEC_TEMP) ? 0 : 1;

  temp_init = -1.0;
  temp_applied = 0;
  timestep_warned = 0;
  thermostat = 0;
  temp_damp = start_value = stop_value = 0.0;
  nmax = 0;

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "temp") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix spam/rk4 temp", error);
      temp_init = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (temp_init < 0.0)
        error->all(FLERR, iarg + 1, "Fix spam/rk4 temp must be >= 0, got {}", temp_init);
      iarg += 2;
    } else if (strcmp(arg[iarg], "thermostat") == 0) {
      iarg += parse_thermostat(narg, arg, iarg, "Fix spam/rk4");
    } else
      error->all(FLERR, iarg, "Unknown fix spam/rk4 keyword: {}", arg[iarg]);
  }
}

/* ----------------------------------------------------------------------
   thermostat Tstart [Tstop] Tdamp at arg[iarg]: returns the words used
------------------------------------------------------------------------- */

int FixSPAMRK4::parse_thermostat(int narg, char **arg, int iarg, const char *command)
{
  int nvalues = 0;
  while (iarg + 1 + nvalues < narg && is_value(arg[iarg + 1 + nvalues])) nvalues++;
  if (nvalues < 2 || nvalues > 3)
    error->all(FLERR, "{} thermostat needs Tstart [Tstop] Tdamp (2 or 3 values), got {}", command,
               nvalues);
  parse_target(arg[iarg + 1], temp_start, command);
  parse_target(arg[iarg + nvalues - 1], temp_stop, command);
  temp_damp = utils::numeric(FLERR, arg[iarg + nvalues], false, lmp);
  if (temp_damp <= 0.0)
    error->all(FLERR, "{} thermostat Tdamp must be > 0, got {}", command, temp_damp);
  thermostat = 1;
  return 1 + nvalues;
}

void FixSPAMRK4::parse_target(const char *text, Target &target, const char *command)
{
  target = Target();
  if (utils::strmatch(text, "^v_")) {
    target.variable = text + 2;
    return;
  }
  target.value = utils::numeric(FLERR, text, false, lmp);
  if (target.value < 0.0)
    error->all(FLERR, "{} thermostat temperature must be >= 0, got {}", command, target.value);
}

/* ----------------------------------------------------------------------
   fix_modify ID thermostat Tstart [Tstop] Tdamp | thermostat off
------------------------------------------------------------------------- */

int FixSPAMRK4::modify_param(int narg, char **arg)
{
  // fix_modify ID stage_fixes NAME: the string variable NAME lists STAGE_FIX_STYLES, for a
  // program that must know which fixes this fix applies in every stage (stateless forces)
  if (strcmp(arg[0], "stage_fixes") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "fix_modify stage_fixes", error);
    std::string styles;
    for (const char *name : STAGE_FIX_STYLES) {
      if (!styles.empty()) styles += ' ';
      styles += name;
    }
    input->variable->set(fmt::format("{} string \"{}\"", arg[1], styles));
    return 2;
  }
  if (strcmp(arg[0], "thermostat") != 0) return 0;
  if (narg >= 2 && strcmp(arg[1], "off") == 0) {
    thermostat = 0;
    return 2;
  }
  return parse_thermostat(narg, arg, 0, "Fix_modify spam/rk4");    // variables: found in init()
}

/* ---------------------------------------------------------------------- */

FixSPAMRK4::~FixSPAMRK4()
{
  delete[] extlist;
  memory->destroy(x0);
  memory->destroy(v0);
  memory->destroy(e0);
  memory->destroy(xsum);
  memory->destroy(vsum);
  memory->destroy(esum);
}

/* ---------------------------------------------------------------------- */

int FixSPAMRK4::setmask()
{
  return INITIAL_INTEGRATE | PRE_FORCE | POST_FORCE;    // PRE_FORCE for setup_pre_force()
}

/* ---------------------------------------------------------------------- */

void FixSPAMRK4::init()
{
  pair = dynamic_cast<PairSPAMVdw *>(force->pair_match("^spam/vdw", 0));
  if (!pair) error->all(FLERR, "Fix spam/rk4 requires pair_style spam/vdw");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix spam/rk4 does not support run_style respa");
  if (force->kspace) error->all(FLERR, "Fix spam/rk4 does not support kspace styles");
  if (neighbor->every != 1 || neighbor->delay != 0 || !neighbor->dist_check)
    error->all(FLERR, "Fix spam/rk4 requires neigh_modify every 1 delay 0 check yes");

  // other fixes: no second integrator; force-adding fixes must be ones that can act in
  // every stage; fixes acting once per step (end_of_step, post_integrate, ...) keep their meaning
  stage_fixes.clear();
  thread_fixes.clear();
  for (auto &ifix : modify->get_fix_list()) {
    if (ifix == this) continue;
    if (strcmp(ifix->style, "OMP") == 0) {    // package omp: clears per-thread sums
      thread_fixes.push_back(ifix);
      continue;
    }
    if (ifix->time_integrate)
      error->all(FLERR, "Fix spam/rk4 cannot be combined with time integrator fix {} (style {})",
                 ifix->id, ifix->style);
    const int mask = ifix->setmask();
    if (!(mask & (PRE_FORCE | PRE_REVERSE | POST_FORCE))) continue;
    if ((mask & (PRE_FORCE | PRE_REVERSE)) || !is_stage_fix(ifix, lmp))
      error->all(FLERR,
                 "Fix spam/rk4 cannot apply fix {} (style {}) in its RK4 stages; supported "
                 "force fixes are addforce, addtorque, aveforce, enforce2d, gravity, lineforce, "
                 "planeforce, setforce, viscous and wall/harmonic|lj93|lj126|lj1043|morse",
                 ifix->id, ifix->style);
    stage_fixes.push_back(ifix);
  }

  for (Target *target : {&temp_start, &temp_stop}) {
    if (!thermostat || target->variable.empty()) continue;
    target->ivariable = input->variable->find(target->variable.c_str());
    if (target->ivariable < 0)
      error->all(FLERR, "Fix spam/rk4 thermostat: variable {} does not exist", target->variable);
    if (!input->variable->equalstyle(target->ivariable))
      error->all(FLERR, "Fix spam/rk4 thermostat: variable {} is not equal-style", target->variable);
  }
}

/* ----------------------------------------------------------------------
   temp keyword: set u_i so that T_i = temp_init, at the first run only
   (not after read_restart); needs the densities, hence the extra pass
------------------------------------------------------------------------- */

void FixSPAMRK4::setup_pre_force(int /*vflag*/)
{
  if (temp_init < 0.0 || temp_applied) return;
  pair->compute_densities();
  pair->set_temperature(groupbit, temp_init);
  temp_applied = 1;
}

/* ---------------------------------------------------------------------- */

void FixSPAMRK4::setup(int vflag)
{
  timestep_warned = 0;
  check_timestep(true);
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   the stable time step of each mechanism from the state just evaluated:
   printed at the start of each run, checked every TIMESTEP_CHECK steps;
   a warning (once per run) when the time step exceeds it
------------------------------------------------------------------------- */

void FixSPAMRK4::check_timestep(bool report)
{
  const auto limits = pair->timestep_limits();
  const double damp = thermostat ? temp_damp : NO_LIMIT;
  const double named[] = {limits.acoustic, limits.viscous, limits.thermal, limits.force, damp};
  const char *const names[] = {"sound", "viscosity", "heat conduction", "acceleration", "thermostat"};
  int worst = 0;
  for (int k = 1; k < 5; k++)
    if (named[k] < named[worst]) worst = k;
  auto shown = [](double dt) { return dt < NO_LIMIT ? fmt::format("{:.3g}", dt) : std::string("-"); };

  if (report && comm->me == 0) {
    std::string text = fmt::format("Fix spam/rk4 stable timestep estimate {} (", shown(named[worst]));
    for (int k = 0; k < 5; k++) text += fmt::format("{}{} {}", k ? ", " : "", names[k], shown(named[k]));
    utils::logmesg(lmp, text + fmt::format("); timestep {}\n", update->dt));
  }
  if (update->dt > named[worst] && !timestep_warned) {
    timestep_warned = 1;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix spam/rk4: timestep {} exceeds the stable estimate {} ({}) at step {}; "
                     "the energy may drift and atoms may become unphysical",
                     update->dt, shown(named[worst]), names[worst], update->ntimestep);
  }
}

/* ----------------------------------------------------------------------
   one RK4 step of y = (x, v, m u): y' = (v, f/m, d(m u)/dt).
   k1 is the force evaluation LAMMPS made at the end of the previous step
   (or in setup); k2..k4 are evaluated here; LAMMPS's regular evaluation
   after this step then is k1 of the next one.
------------------------------------------------------------------------- */

void FixSPAMRK4::initial_integrate(int /*vflag*/)
{
  grow_arrays();
  const double dt = update->dt;
  double **x = atom->x;
  double **v = atom->v;
  double *esph = atom->esph;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++) {
      x0[i][k] = x[i][k];
      v0[i][k] = v[i][k];
      xsum[i][k] = vsum[i][k] = 0.0;
    }
    e0[i] = esph[i];
    esum[i] = 0.0;
  }

  // track how far atoms get from where the neighbor list was built
  double maxdispsq = 0.0;
  stage(1.0 / 6.0, 0.5 * dt, maxdispsq);
  evaluate_forces(0.5 * dt);
  stage(2.0 / 6.0, 0.5 * dt, maxdispsq);
  evaluate_forces(0.5 * dt);
  stage(2.0 / 6.0, dt, maxdispsq);
  evaluate_forces(dt);
  stage(1.0 / 6.0, 0.0, maxdispsq);

  // final state y0 + dt sum(b_s k_s); also bound where the next step's stages can get:
  // current displacement plus twice this step's displacement (room for acceleration)
  double **xhold = neighbor->get_xhold();
  double reach = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double stepsq = 0.0;
    for (int k = 0; k < 3; k++) {
      x[i][k] = x0[i][k] + dt * xsum[i][k];
      v[i][k] = v0[i][k] + dt * vsum[i][k];
      stepsq += (x[i][k] - x0[i][k]) * (x[i][k] - x0[i][k]);
    }
    esph[i] = e0[i] + dt * esum[i];
    reach = MAX(reach, sqrt(displacement_sq(i, xhold)) + 2.0 * sqrt(stepsq));
  }

  double local[2] = {maxdispsq, reach}, global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, world);
  const double halfskin = 0.5 * neighbor->skin;
  if (global[0] > halfskin * halfskin)
    error->all(FLERR,
               "Fix spam/rk4: an atom moved {:.6g} > skin/2 = {:.6g} from its position at the last "
               "neighbor list build within step {}; if the timestep ({:.6g}) exceeds the stable "
               "estimate printed at the start of the run, reduce it, else increase the skin",
               sqrt(global[0]), halfskin, update->ntimestep, update->dt);
  if (global[1] > halfskin) next_reneighbor = update->ntimestep;
}

/* ----------------------------------------------------------------------
   add weight * k to the sums, with k = (v, f/m, desph) of the current state;
   then, if advance > 0, move to the next stage state y0 + advance * k
------------------------------------------------------------------------- */

void FixSPAMRK4::stage(double weight, double advance, double &maxdispsq)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *esph = atom->esph;
  double *desph = atom->desph;
  const int *mask = atom->mask;
  const int *type = atom->type;
  double **xhold = neighbor->get_xhold();
  const double ftm2v = force->ftm2v;

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double minv = ftm2v / atom->mass[type[i]];
    for (int k = 0; k < 3; k++) {
      const double acc = f[i][k] * minv;
      xsum[i][k] += weight * v[i][k];
      vsum[i][k] += weight * acc;
      if (advance > 0.0) {
        x[i][k] = x0[i][k] + advance * v[i][k];
        v[i][k] = v0[i][k] + advance * acc;
      }
    }
    esum[i] += weight * desph[i];
    if (advance > 0.0) {
      esph[i] = e0[i] + advance * desph[i];
      maxdispsq = MAX(maxdispsq, displacement_sq(i, xhold));
    }
  }
}

/* ----------------------------------------------------------------------
   forces at a stage state, a time advance after the start of the step, as
   Verlet computes them, plus the stage fixes and the thermostat
------------------------------------------------------------------------- */

void FixSPAMRK4::evaluate_forces(double advance)
{
  comm->forward_comm();
  update->integrate->force_clear();
  for (auto &ifix : thread_fixes) ifix->pre_force(0);
  force->pair->compute(0, 0);
  if (force->newton) comm->reverse_comm();
  for (auto &ifix : stage_fixes) ifix->post_force(0);
  add_thermostat(advance - update->dt);
}

/* ----------------------------------------------------------------------
   the end of a step (or the set-up) is the start of the next one: the
   variables of the thermostat are evaluated here, once per step
------------------------------------------------------------------------- */

void FixSPAMRK4::post_force(int /*vflag*/)
{
  if (update->ntimestep % TIMESTEP_CHECK == 0) check_timestep(false);
  evaluate_targets();
  add_thermostat(0.0);
}

void FixSPAMRK4::evaluate_targets()
{
  if (!thermostat) return;
  if (temp_start.ivariable < 0 && temp_stop.ivariable < 0) return;
  modify->clearstep_compute();
  start_value = temp_start.ivariable < 0 ? 0.0 : input->variable->compute_equal(temp_start.ivariable);
  stop_value = temp_stop.ivariable < 0 ? 0.0 : input->variable->compute_equal(temp_stop.ivariable);
  modify->addstep_compute(update->ntimestep + 1);
  for (double value : {start_value, stop_value})
    if (!(value >= 0.0))
      error->all(FLERR, "Fix spam/rk4 thermostat: variable target temperature {} at step {} must be >= 0",
                 value, update->ntimestep);
}

/* ----------------------------------------------------------------------
   thermostat: d(m_i u_i)/dt += m_i k (T_target - T_i) / T_damp, with the
   target ramped from Tstart to Tstop over the run as in fix nvt, at the
   time of the state: offset (<= 0) after the current step
------------------------------------------------------------------------- */

void FixSPAMRK4::add_thermostat(double offset)
{
  if (!thermostat) return;
  const double tstart = temp_start.ivariable < 0 ? temp_start.value : start_value;
  const double tstop = temp_stop.ivariable < 0 ? temp_stop.value : stop_value;
  const bigint span = update->endstep - update->beginstep;
  const double elapsed = (update->ntimestep - update->beginstep) + offset / update->dt;
  const double target = span > 0 ? tstart + (elapsed / span) * (tstop - tstart) : tstart;

  const double *temperature = pair->temperature_array();
  const double kboltz = pair->boltzmann();
  double *desph = atom->desph;
  const int *mask = atom->mask;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      desph[i] += atom->mass[type[i]] * kboltz * (target - temperature[i]) / temp_damp;
}

/* ---------------------------------------------------------------------- */

double FixSPAMRK4::displacement_sq(int i, double **xhold) const
{
  const double dx = atom->x[i][0] - xhold[i][0];
  const double dy = atom->x[i][1] - xhold[i][1];
  const double dz = atom->x[i][2] - xhold[i][2];
  return dx * dx + dy * dy + dz * dz;
}

/* ----------------------------------------------------------------------
   [1] kinetic energy, [2] internal energy, [3] their sum, [4] L_z about the
   group's centre of mass, [5] mass-weighted mean temperature, [6] L_x and
   [7] L_y about the centre of mass (appended for 3d; 0 in 2d)
------------------------------------------------------------------------- */

double FixSPAMRK4::compute_vector(int n)
{
  if (n == VEC_LX || n == VEC_LY || n == VEC_LZ) {
    double xcm[3], angmom[3];
    const double masstotal = group->mass(igroup);
    group->xcm(igroup, masstotal, xcm);
    group->angmom(igroup, xcm, angmom);
    return angmom[n == VEC_LX ? 0 : (n == VEC_LY ? 1 : 2)];
  }

  if (n == VEC_TEMP) return (pair && pair->temperature_array()) ? pair->mean_temperature(groupbit) : 0.0;

  double **v = atom->v;
  const double *esph = atom->esph;
  const int *mask = atom->mask;
  const int *type = atom->type;
  double local[2] = {0.0, 0.0};    // ke, m u
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = atom->mass[type[i]];
    local[0] += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    local[1] += esph[i];
  }
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  global[0] *= force->mvv2e;

  if (n == VEC_KINETIC) return global[0];
  if (n == VEC_INTERNAL) return global[1];
  return global[0] + global[1];    // VEC_TOTAL
}

/* ---------------------------------------------------------------------- */

void FixSPAMRK4::write_restart(FILE *fp)
{
  double list[1] = {(double) temp_applied};
  if (comm->me == 0) {
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(list), 1, fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixSPAMRK4::restart(char *buf)
{
  auto list = (double *) buf;
  temp_applied = (int) list[0];
}

/* ---------------------------------------------------------------------- */

void FixSPAMRK4::grow_arrays()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  memory->grow(x0, nmax, 3, "spam/rk4:x0");
  memory->grow(v0, nmax, 3, "spam/rk4:v0");
  memory->grow(e0, nmax, "spam/rk4:e0");
  memory->grow(xsum, nmax, 3, "spam/rk4:xsum");
  memory->grow(vsum, nmax, 3, "spam/rk4:vsum");
  memory->grow(esum, nmax, "spam/rk4:esum");
}

/* ---------------------------------------------------------------------- */

double FixSPAMRK4::memory_usage()
{
  return (double) nmax * 14 * sizeof(double);
}
