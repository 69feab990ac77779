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
#include "neigh_list.h"
#include "pair_spam_vdw.h"
#include "spam_random.h"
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

// the global vector, f_ID[1] ... f_ID[8]; L_x and L_y were appended for 3d, then the friction
// step's iteration count
enum {
  VEC_KINETIC,
  VEC_INTERNAL,
  VEC_TOTAL,
  VEC_LZ,
  VEC_TEMP,
  VEC_LX,
  VEC_LY,
  VEC_FRICTION_ITERATIONS,
  VEC_WALL_IMPULSE_X,
  VEC_WALL_IMPULSE_Y,
  VEC_WALL_IMPULSE_Z,
  VEC_WALL_WORK,
  NVECTOR
};

// a value of the thermostat keyword: a number or an equal-style variable v_name
bool is_value(const char *word)
{
  return utils::strmatch(word, "^v_") || utils::is_double(word);
}

constexpr bigint TIMESTEP_CHECK = 10;    // steps between checks of the stable time step
constexpr double NO_LIMIT = 1.0e300;

// the friction step solves its implicit equations by Jacobi iteration in the pairs, which
// contracts by at most dt times the coupling of friction_rates() per iteration: the time step
// estimate keeps that below
// FRICTION_CONTRACTION; the iteration stops when the impulses change by less than
// FRICTION_TOLERANCE of their size.  The pairwise conduction is implicit too, and its Jacobi
// iteration (with the diagonal) converges at any time step.
constexpr double FRICTION_CONTRACTION = 0.5;
// the random heat's Gaussian step must stay small against T: its relative rms per step is kept
// below HEAT_NOISE_STEP, so that a step that would take a T below zero is a 10-sigma event
constexpr double HEAT_NOISE_STEP = 0.1;
constexpr double FRICTION_TOLERANCE = 1.0e-12;
constexpr int FRICTION_MAX_ITERATIONS = 100;

// what the fix's forward and reverse communication moves
enum { COMM_VTRIAL, COMM_IMPULSE, COMM_HEAT, COMM_TTRIAL, COMM_TSUMS };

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
    vsum(nullptr), esum(nullptr), nmax_ghost(0), vstart(nullptr), vtrial(nullptr),
    impulse(nullptr), heat(nullptr), tsums(nullptr), ttrial(nullptr), tdiag(nullptr),
    trhs(nullptr), comm_mode(COMM_VTRIAL), iterations_last(0), moving_group(-1), movingbit(0)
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
  for (int k = 0; k < NVECTOR; k++)
    extlist[k] = (k == VEC_TEMP || k == VEC_FRICTION_ITERATIONS) ? 0 : 1;

  temp_init = -1.0;
  temp_applied = 0;
  timestep_warned = 0;
  thermostat = 0;
  temp_damp = start_value = stop_value = 0.0;
  nmax = 0;
  for (double &value : wall_totals) value = 0.0;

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
    } else if (strcmp(arg[iarg], "fluctuations") == 0) {
      iarg += parse_fluctuations(narg, arg, iarg);
    } else if (strcmp(arg[iarg], "friction") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix spam/rk4 friction", error);
      fluct.friction = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (fluct.friction <= 0.0)
        error->all(FLERR, iarg + 1, "Fix spam/rk4 friction must be > 0, got {}", fluct.friction);
      iarg += 2;
    } else if (strcmp(arg[iarg], "walls") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix spam/rk4 walls", error);
      if (moving_group >= 0)
        error->all(FLERR, iarg, "Fix spam/rk4 keyword walls is given twice (give one group)");
      moving_group = group->find(arg[iarg + 1]);
      if (moving_group < 0)
        error->all(FLERR, iarg + 1, "Fix spam/rk4 walls: group {} does not exist", arg[iarg + 1]);
      movingbit = group->bitmask[moving_group];
      iarg += 2;
    } else
      error->all(FLERR, iarg, "Unknown fix spam/rk4 keyword: {}", arg[iarg]);
  }
  if (fluct.friction > 0.0 && fluct.kb <= 0.0)
    error->all(FLERR, "Fix spam/rk4 friction needs the fluctuations keyword with KB > 0");
  if (fluct.kb > 0.0) {
    comm_forward = 3;
    comm_reverse = 3;
    time_depend = 1;    // the random numbers are keyed by the step: no reset_timestep
  }
}

/* ----------------------------------------------------------------------
   fluctuations KB SEED at arg[iarg]: returns the words used
------------------------------------------------------------------------- */

int FixSPAMRK4::parse_fluctuations(int narg, char **arg, int iarg)
{
  if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix spam/rk4 fluctuations", error);
  fluct.kb = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  if (fluct.kb < 0.0)
    error->all(FLERR, iarg + 1, "Fix spam/rk4 fluctuations KB must be >= 0, got {}", fluct.kb);
  fluct.seed = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
  if (fluct.seed <= 0)
    error->all(FLERR, iarg + 2, "Fix spam/rk4 fluctuations seed must be a positive integer, got {}",
               arg[iarg + 2]);
  return 3;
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
  memory->destroy(vstart);
  memory->destroy(vtrial);
  memory->destroy(impulse);
  memory->destroy(heat);
  memory->destroy(tsums);
  memory->destroy(ttrial);
  memory->destroy(tdiag);
  memory->destroy(trhs);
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
  check_groups();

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

  init_fluctuations();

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
  if (fluct.kb > 0.0) {    // the friction pairs of the current state, for the time step estimate
    grow_ghost_arrays();
    for (int i = 0; i < atom->nlocal + atom->nghost; i++)
      for (int k = 0; k < 3; k++) vstart[i][k] = atom->v[i][k];
    build_friction_pairs();
  }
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
  const auto rates = friction_rates();
  const double friction = rates.coupling > 0.0 ? FRICTION_CONTRACTION / rates.coupling : NO_LIMIT;
  const double heat_noise =
      rates.heat_noise > 0.0 ? HEAT_NOISE_STEP * HEAT_NOISE_STEP / rates.heat_noise : NO_LIMIT;
  const double named[] = {limits.acoustic, limits.viscous, limits.thermal, limits.force,
                          damp,            friction,       heat_noise};
  const char *const names[] = {"sound",      "viscosity", "heat conduction", "acceleration",
                               "thermostat", "friction",  "random heat"};
  // the fluctuations' entries are shown only with them, so that logs without keep their form
  const int nshown = fluct.kb > 0.0 ? 7 : 5;
  int worst = 0;
  for (int k = 1; k < nshown; k++)
    if (named[k] < named[worst]) worst = k;
  auto shown = [](double dt) { return dt < NO_LIMIT ? fmt::format("{:.3g}", dt) : std::string("-"); };

  if (report && comm->me == 0) {
    std::string text = fmt::format("Fix spam/rk4 stable timestep estimate {} (", shown(named[worst]));
    for (int k = 0; k < nshown; k++)
      text += fmt::format("{}{} {}", k ? ", " : "", names[k], shown(named[k]));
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
   the group must hold no wall atoms (the pair style's wall types), the
   walls group nothing else
------------------------------------------------------------------------- */

void FixSPAMRK4::check_groups()
{
  bigint counts_local[2] = {0, 0}, counts[2];
  for (int i = 0; i < atom->nlocal; i++) {
    const bool wall = pair->wall_type(atom->type[i]);
    if ((atom->mask[i] & groupbit) && wall) counts_local[0]++;
    if ((atom->mask[i] & movingbit) && !wall) counts_local[1]++;
  }
  MPI_Allreduce(counts_local, counts, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  if (counts[0])
    error->all(FLERR,
               "Fix spam/rk4: group {} holds {} wall atoms (types of pair_coeff ... wall); "
               "it integrates the fluid: give it a group of fluid atoms, and moving walls to "
               "the keyword walls",
               group->names[igroup], counts[0]);
  if (counts[1])
    error->all(FLERR,
               "Fix spam/rk4 walls: group {} holds {} atoms that are not of a wall type "
               "(pair_coeff W W wall)",
               group->names[moving_group], counts[1]);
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
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & movingbit)
      for (int k = 0; k < 3; k++) x0[i][k] = x[i][k];
  for (double &value : wall_step) value = 0.0;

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
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & movingbit)) continue;
    double stepsq = 0.0;
    for (int k = 0; k < 3; k++) {
      x[i][k] = x0[i][k] + dt * v[i][k];
      stepsq += dt * dt * v[i][k] * v[i][k];
    }
    reach = MAX(reach, sqrt(displacement_sq(i, xhold)) + 2.0 * sqrt(stepsq));
  }
  sum_wall_exchange(dt);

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
  fluctuation_step();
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
  if (pair->has_walls()) wall_stage(weight, advance, maxdispsq);
}

/* ----------------------------------------------------------------------
   the walls in a stage: add weight * (the stage's force on the wall atoms,
   and their power on the fluid, -f.v) to this step's sums; move the atoms
   of the walls group to x0 + advance v (constant velocities: exact)
------------------------------------------------------------------------- */

void FixSPAMRK4::wall_stage(double weight, double advance, double &maxdispsq)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const int *mask = atom->mask;
  const int *type = atom->type;
  double **xhold = neighbor->get_xhold();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!pair->wall_type(type[i])) continue;
    for (int k = 0; k < 3; k++) {
      wall_step[k] += weight * f[i][k];
      wall_step[3] -= weight * f[i][k] * v[i][k];
    }
    if (advance > 0.0 && (mask[i] & movingbit)) {
      for (int k = 0; k < 3; k++) x[i][k] = x0[i][k] + advance * v[i][k];
      maxdispsq = MAX(maxdispsq, displacement_sq(i, xhold));
    }
  }
}

/* ----------------------------------------------------------------------
   after a step: the impulse the walls took up and the work they did on the
   fluid in it, dt sum_s b_s (...) of the stage sums, added to the totals
------------------------------------------------------------------------- */

void FixSPAMRK4::sum_wall_exchange(double dt)
{
  if (!pair->has_walls()) return;
  double step[4];
  MPI_Allreduce(wall_step, step, 4, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < 4; k++) wall_totals[k] += dt * step[k];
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

/* ----------------------------------------------------------------------
   fluctuations: the friction's shear viscosity (the fluid's eta unless the
   friction keyword sets it) is taken out of the SPH stress, and so is the
   bulk viscosity the central friction brings, up to the fluid's eta_v; the
   heat conduction moves from the SPH heat flux to a pairwise conduction of
   the same kappa; so every dissipation has its random counterpart
------------------------------------------------------------------------- */

void FixSPAMRK4::init_fluctuations()
{
  if (fluct.kb <= 0.0) return;
  const int dim = pair->dimension();
  const double shear = fluct.friction > 0.0 ? fluct.friction : pair->shear_viscosity();
  if (shear <= 0.0)
    error->all(FLERR, "Fix spam/rk4 fluctuations need a friction: the fluid's shear viscosity "
                      "eta is 0, so give the keyword friction with the friction's viscosity");
  // gamma_ij = c m_i m_j F(r)/(rho_i rho_j), F = -w'(r)/r, has the shear viscosity c/(2(d+2))
  // and the bulk viscosity (1 + 2/d) times that (doc/notes/fluctuations.md)
  fluct.coefficient = 2.0 * (dim + 2) * shear;
  const double bulk = shear * (1.0 + 2.0 / dim);
  // lambda_ij = c m_i m_j F(r)/(rho_i rho_j) conducts heat as kappa = c/2 (Cleary & Monaghan)
  const double kappa = pair->conductivity();
  fluct.conduction = 2.0 * kappa;
  pair->delegate_transport(shear, bulk, kappa);

  // the friction acts between fluid atoms of the group: all of them must be in it
  bigint outside_local = 0, outside;
  for (int i = 0; i < atom->nlocal; i++)
    if (pair->fluid_type(atom->type[i]) && !(atom->mask[i] & groupbit)) outside_local++;
  MPI_Allreduce(&outside_local, &outside, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (outside)
    error->all(FLERR,
               "Fix spam/rk4 fluctuations: {} atoms of the SPAM fluid are not in group {}; the "
               "fluctuations act on the whole fluid, so the group must contain it",
               outside, group->names[igroup]);

  if (comm->me == 0)
    utils::logmesg(lmp,
                   "Fix spam/rk4 fluctuations: KB = {}, seed {}; pair friction of shear viscosity "
                   "{} and bulk viscosity {:.6g}, pair conduction kappa {}; SPH eta now {:.6g}, "
                   "eta_v {:.6g}, kappa 0; total shear viscosity {:.6g}, bulk {:.6g}\n",
                   fluct.kb, fluct.seed, shear, bulk, kappa, pair->sph_shear_viscosity(),
                   pair->sph_bulk_viscosity(), shear + pair->sph_shear_viscosity(),
                   bulk + pair->sph_bulk_viscosity());
}

/* ----------------------------------------------------------------------
   the stochastic step after each RK4 step, at the step's final positions:
   each pair of fluid atoms closer than h exchanges the impulse
     p_ij e_ij = [R_ij - gamma_ij dt e_ij.(v_i + v'_i - v_j - v'_j)/2] e_ij
   (Crank-Nicolson friction, a Gaussian random impulse R_ij of variance
   2 gamma_ij KB Theta_ij dt, Theta_ij the harmonic mean of T_i and T_j),
   which leaves the Maxwell distribution of KB T exactly invariant; the
   kinetic energy it changes goes to the two internal energies, so that
   the step conserves energy, momentum and angular momentum exactly.
   The pairs also exchange heat: lambda_ij dt (T_j - T_i) with its random
   part (build_friction_pairs())
------------------------------------------------------------------------- */

void FixSPAMRK4::fluctuation_step()
{
  if (fluct.kb <= 0.0) return;
  comm->forward_comm();    // the ghosts at the final positions and velocities of the step
  grow_ghost_arrays();
  double **v = atom->v;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 3; k++) vstart[i][k] = vtrial[i][k] = v[i][k];
  build_friction_pairs();

  int iteration = 0;
  double change = 1.0;
  while (change > FRICTION_TOLERANCE) {
    if (++iteration > FRICTION_MAX_ITERATIONS)
      error->all(FLERR,
                 "Fix spam/rk4 fluctuations: the friction step did not converge in {} iterations "
                 "at step {}; the timestep {} exceeds the friction's estimate (see the start of "
                 "the run): reduce it",
                 FRICTION_MAX_ITERATIONS, update->ntimestep, update->dt);
    change = friction_iteration();
  }
  iterations_last = iteration;
  friction_heat();
}

/* ----------------------------------------------------------------------
   the pairs of fluid atoms of the group closer than h, with gamma_ij dt/2,
   the random impulse of this step, and the heat exchanged by conduction,
   as in energy-conserving DPD (Avalos & Mackie 1997; Espanol 1997):
     dE_i = lambda_ij [(T_j - T_i) + KB (T_j/C_i - T_i/C_j)] dt
            + (2 KB lambda_ij T_i T_j dt)^(1/2) xi_ij
   with C = m k the particles' heat capacity; the second drift term is the
   one the fluctuation-dissipation theorem asks for because the noise
   depends on T (doc/notes/fluctuations.md)
------------------------------------------------------------------------- */

void FixSPAMRK4::build_friction_pairs()
{
  friction_pairs.clear();
  const SPAM::Kernel &kernel = pair->short_kernel();
  const double cutsq = kernel.range() * kernel.range();
  const double dt = update->dt;
  const double *temperature = pair->temperature_array();
  double **x = atom->x;
  const double *rho = atom->rho;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const auto seed = (uint32_t) fluct.seed;
  const double kboltz = pair->boltzmann();
  NeighList *list = pair->list;
  auto member = [&](int i) { return (mask[i] & groupbit) && pair->fluid_type(type[i]); };

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!member(i)) continue;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!member(j)) continue;
      FrictionPair fp;
      double rsq = 0.0;
      for (int k = 0; k < 3; k++) {
        fp.e[k] = x[i][k] - x[j][k];
        rsq += fp.e[k] * fp.e[k];
      }
      if (rsq >= cutsq || rsq == 0.0) continue;
      const double r = sqrt(rsq);
      for (int k = 0; k < 3; k++) fp.e[k] /= r;
      const double mi = mass[type[i]], mj = mass[type[j]];
      const double weight = mi * mj * (-kernel.dw_over_r(r)) / (rho[i] * rho[j]);
      const double gamma = fluct.coefficient * weight;
      const double lambda = fluct.conduction * weight;
      const double ti = MAX(temperature[i], 0.0), tj = MAX(temperature[j], 0.0);
      const double theta = (ti > 0.0 && tj > 0.0) ? 2.0 * ti * tj / (ti + tj) : 0.0;
      const double ci = mi * kboltz, cj = mj * kboltz;
      // the noise's variance 2 gamma KB Theta depends on the energies it changes: the friction
      // that keeps exp(S/KB) stationary is then larger by KB (dTheta/dE_i + dTheta/dE_j)/2
      const double drift = theta > 0.0
          ? 1.0 + 0.25 * fluct.kb * theta * theta * (1.0 / (ti * ti * ci) + 1.0 / (tj * tj * cj))
          : 1.0;
      double normal[2];
      SPAM::pair_normals(seed, tag[i], tag[j], update->ntimestep, normal);
      fp.i = i;
      fp.j = j;
      fp.half_gamma_dt = 0.5 * gamma * drift * dt;
      fp.self = fp.half_gamma_dt * (1.0 / mi + 1.0 / mj);
      const double noise = sqrt(2.0 * gamma * fluct.kb * theta * dt) * normal[0];
      // the random heat is antisymmetric: the atom of the smaller ID gets +, its partner -
      const double heat_sign = tag[i] < tag[j] ? 1.0 : -1.0;
      fp.half_lambda_dt = 0.5 * lambda * dt;
      fp.heat_noise = heat_sign * sqrt(2.0 * fluct.kb * lambda * ti * tj * dt) * normal[1];
      double relative = 0.0;
      for (int k = 0; k < 3; k++) relative += fp.e[k] * (vstart[i][k] - vstart[j][k]);
      fp.fixed = noise - fp.half_gamma_dt * relative;
      fp.impulse = 0.0;
      friction_pairs.push_back(fp);
    }
  }
}

/* ----------------------------------------------------------------------
   one Jacobi iteration of the implicit friction: the pair impulses from the
   trial velocities, then v' = v + sum_j p_ij e_ij / m_i; returns the largest
   change of v' relative to the largest velocity change (all ranks)
------------------------------------------------------------------------- */

double FixSPAMRK4::friction_iteration()
{
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nsum = newton_pair ? nlocal + atom->nghost : nlocal;
  for (int i = 0; i < nsum; i++) impulse[i][0] = impulse[i][1] = impulse[i][2] = 0.0;

  if (pair->dimension() == 3) pair_impulses<3>();
  else pair_impulses<2>();
  if (newton_pair) {
    comm_mode = COMM_IMPULSE;
    comm->reverse_comm(this, 3);
  }

  double local[2] = {0.0, 0.0};    // max |v' - v'_trial|, max |v' - v|
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double minv = 1.0 / mass[type[i]];
    for (int k = 0; k < 3; k++) {
      const double dv = impulse[i][k] * minv;
      const double vnew = vstart[i][k] + dv;
      local[0] = MAX(local[0], fabs(vnew - vtrial[i][k]));
      local[1] = MAX(local[1], fabs(dv));
      vtrial[i][k] = vnew;
    }
  }
  comm_mode = COMM_VTRIAL;
  comm->forward_comm(this, 3);

  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, world);
  return global[1] > 0.0 ? global[0] / global[1] : 0.0;
}

/* ----------------------------------------------------------------------
   p_ij = R_ij - gamma_ij dt/2 e.(v_i + v'_i - v_j - v'_j) for each friction pair, solved for
   p_ij with the other pairs' impulses of the last iteration (Jacobi in the pairs: a pair whose
   friction is strong, as between two vapour particles, converges at once), summed into the
   impulses of both atoms; the pairs of one atom i are consecutive, so i's sum stays in
   registers
------------------------------------------------------------------------- */

template <int DIM> void FixSPAMRK4::pair_impulses()
{
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double **_noalias const imp = impulse;
  const double *const *_noalias const vt = vtrial;
  FrictionPair *fp = friction_pairs.data();
  FrictionPair *const end = fp + friction_pairs.size();
  while (fp < end) {
    const int i = fp->i;
    double vi[DIM], sum[DIM] = {};
    for (int k = 0; k < DIM; k++) vi[k] = vt[i][k];
    for (; fp < end && fp->i == i; ++fp) {
      const int j = fp->j;
      double relative = 0.0;
      for (int k = 0; k < DIM; k++) relative += fp->e[k] * (vi[k] - vt[j][k]);
      // Jacobi in the pairs: p_ij solved with the other pairs' impulses of the last iteration
      // (v'_i - v_i = sum_q p_q e_q/m_i, of which p_ij e/m_i is the pair's own)
      const double p = (fp->fixed - fp->half_gamma_dt * relative + fp->self * fp->impulse) /
          (1.0 + fp->self);
      fp->impulse = p;
      for (int k = 0; k < DIM; k++) sum[k] += p * fp->e[k];
      if (newton_pair || j < nlocal)
        for (int k = 0; k < DIM; k++) imp[j][k] -= p * fp->e[k];
    }
    for (int k = 0; k < DIM; k++) imp[i][k] += sum[k];
  }
}

/* ----------------------------------------------------------------------
   the kinetic energy the impulses changed, sum_i m_i (v'_i - v_i).(v_i + v'_i)/2
   = sum_pairs p_ij e_ij.(vbar_i - vbar_j), goes out of the internal energies,
   half from each partner; then the new velocities
------------------------------------------------------------------------- */

void FixSPAMRK4::friction_heat()
{
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nsum = newton_pair ? nlocal + atom->nghost : nlocal;
  for (int i = 0; i < nsum; i++) heat[i] = 0.0;

  for (const auto &fp : friction_pairs) {
    const int i = fp.i, j = fp.j;
    double relative = 0.0;
    for (int k = 0; k < 3; k++)
      relative += fp.e[k] * (vstart[i][k] + vtrial[i][k] - vstart[j][k] - vtrial[j][k]);
    const double half_heat = -0.25 * fp.impulse * relative;
    heat[i] += half_heat;
    if (newton_pair || j < nlocal) heat[j] += half_heat;
  }
  if (newton_pair) {
    comm_mode = COMM_HEAT;
    comm->reverse_comm(this, 1);
  }
  conduction_step();

  double **v = atom->v;
  double *esph = atom->esph;
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++) v[i][k] = vtrial[i][k];
    esph[i] += heat[i];
  }
}

/* ----------------------------------------------------------------------
   sums over the friction pairs of terms(pair, to_i, to_j), ncolumn values
   each, into tsums[i][0 .. ncolumn-1], the ghosts' parts sent to their owners
------------------------------------------------------------------------- */

template <typename Terms> void FixSPAMRK4::conduction_sums(int ncolumn, Terms terms)
{
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nsum = newton_pair ? nlocal + atom->nghost : nlocal;
  for (int i = 0; i < nsum; i++) tsums[i][0] = tsums[i][1] = 0.0;
  for (const auto &fp : friction_pairs) {
    double to_i[2] = {0.0, 0.0}, to_j[2] = {0.0, 0.0};
    terms(fp, to_i, to_j);
    for (int c = 0; c < ncolumn; c++) tsums[fp.i][c] += to_i[c];
    if (newton_pair || fp.j < nlocal)
      for (int c = 0; c < ncolumn; c++) tsums[fp.j][c] += to_j[c];
  }
  if (newton_pair) {
    comm_mode = COMM_TSUMS;
    comm->reverse_comm(this, 2);
  }
}

/* ----------------------------------------------------------------------
   the pairs' heat exchange, Crank-Nicolson in the temperatures T' after it:
     q_ij = a_ij [(Tbar_j - Tbar_i) + KB (Tbar_j/C_i - Tbar_i/C_j)] + noise_ij,
   a_ij = lambda_ij dt, Tbar = (T + T')/2, with C_i (T'_i - T_i) = heat_i +
   sum_j q_ij (heat_i: the friction's, already in heat[]); solved by Jacobi
   iteration with the diagonal, which converges for any dt; q_ij = -q_ji
   whether converged or not, so energy is conserved exactly; adds the
   q_ij to heat[] of the owned atoms
------------------------------------------------------------------------- */

void FixSPAMRK4::conduction_step()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const double *temp0 = pair->temperature_array();
  const double *mass = atom->mass;
  const int *type = atom->type;
  const double kb = fluct.kb, kboltz = pair->boltzmann();
  auto capacity = [&](int i) { return mass[type[i]] * kboltz; };

  // the diagonal C_i + sum_j a_ij (1 + KB/C_j) and the terms of T and the noise
  conduction_sums(2, [&](const FrictionPair &fp, double *to_i, double *to_j) {
    const int i = fp.i, j = fp.j;
    const double a = fp.half_lambda_dt, ci = capacity(i), cj = capacity(j);
    const double given = a * ((temp0[j] - temp0[i]) + kb * (temp0[j] / ci - temp0[i] / cj)) +
        fp.heat_noise;
    to_i[0] = a * (1.0 + kb / cj);
    to_j[0] = a * (1.0 + kb / ci);
    to_i[1] = given;
    to_j[1] = -given;
  });
  for (int i = 0; i < nlocal; i++) {
    tdiag[i] = capacity(i) + tsums[i][0];
    trhs[i] = capacity(i) * temp0[i] + heat[i] + tsums[i][1];
  }
  for (int i = 0; i < nall; i++) ttrial[i] = temp0[i];

  int iteration = 0;
  double change = 1.0;
  while (change > FRICTION_TOLERANCE) {
    if (++iteration > FRICTION_MAX_ITERATIONS)
      error->all(FLERR, "Fix spam/rk4 fluctuations: the conduction step did not converge in {} "
                        "iterations at step {}", FRICTION_MAX_ITERATIONS, update->ntimestep);
    conduction_sums(1, [&](const FrictionPair &fp, double *to_i, double *to_j) {
      const double a = fp.half_lambda_dt;
      to_i[0] = a * (1.0 + kb / capacity(fp.i)) * ttrial[fp.j];
      to_j[0] = a * (1.0 + kb / capacity(fp.j)) * ttrial[fp.i];
    });
    double local[2] = {0.0, 0.0}, global[2];    // max |T'_new - T'|, max |T'_new - T|
    for (int i = 0; i < nlocal; i++) {
      if (!(atom->mask[i] & groupbit)) continue;
      const double tnew = (trhs[i] + tsums[i][0]) / tdiag[i];
      local[0] = MAX(local[0], fabs(tnew - ttrial[i]));
      local[1] = MAX(local[1], fabs(tnew - temp0[i]));
      ttrial[i] = tnew;
    }
    comm_mode = COMM_TTRIAL;
    comm->forward_comm(this, 1);
    MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, world);
    change = global[1] > 0.0 ? global[0] / global[1] : 0.0;
  }

  conduction_sums(1, [&](const FrictionPair &fp, double *to_i, double *to_j) {
    const int i = fp.i, j = fp.j;
    const double ti = temp0[i] + ttrial[i], tj = temp0[j] + ttrial[j];    // 2 Tbar
    const double q = fp.half_lambda_dt *
            ((tj - ti) + kb * (tj / capacity(i) - ti / capacity(j))) +
        fp.heat_noise;
    to_i[0] = q;
    to_j[0] = -q;
  });
  for (int i = 0; i < nlocal; i++) heat[i] += tsums[i][0];
}

/* ----------------------------------------------------------------------
   of the current friction pairs (all ranks), 0 without fluctuations:
   max_i sum_j gamma_ij/(m_i (1 + gamma_ij dt/(2 mu_ij))), mu_ij the reduced
   mass: the coupling between pairs that the friction's Jacobi iteration must
   resolve, which bounds its contraction per unit time step; and
   max_i 2 KB sum_j lambda_ij/C_i^2, which times dt is the variance of the
   relative change of T_i by the random heat in one step
------------------------------------------------------------------------- */

FixSPAMRK4::FrictionRates FixSPAMRK4::friction_rates()
{
  if (fluct.kb <= 0.0) return {0.0, 0.0};
  grow_ghost_arrays();
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nsum = newton_pair ? nlocal + atom->nghost : nlocal;
  for (int i = 0; i < nsum; i++) impulse[i][0] = impulse[i][1] = impulse[i][2] = 0.0;
  const double dt = update->dt;
  for (const auto &fp : friction_pairs) {
    // the pair's coupling to the others, after its own part is solved for exactly
    const double coupling = 2.0 * fp.half_gamma_dt / dt / (1.0 + fp.self);
    const double lambda = 2.0 * fp.half_lambda_dt / dt;
    impulse[fp.i][0] += coupling;
    impulse[fp.i][1] += lambda;
    if (newton_pair || fp.j < nlocal) {
      impulse[fp.j][0] += coupling;
      impulse[fp.j][1] += lambda;
    }
  }
  if (newton_pair) {
    comm_mode = COMM_IMPULSE;
    comm->reverse_comm(this, 3);
  }
  double local[2] = {0.0, 0.0}, global[2];
  for (int i = 0; i < nlocal; i++) {
    const double m = atom->mass[atom->type[i]], c = m * pair->boltzmann();
    local[0] = MAX(local[0], impulse[i][0] / m);
    local[1] = MAX(local[1], 2.0 * fluct.kb * impulse[i][1] / (c * c));
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, world);
  return {global[0], global[1]};
}

/* ---------------------------------------------------------------------- */

int FixSPAMRK4::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    if (comm_mode == COMM_TTRIAL) buf[m++] = ttrial[list[k]];
    else
      for (int c = 0; c < 3; c++) buf[m++] = vtrial[list[k]][c];
  }
  return m;
}

void FixSPAMRK4::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (comm_mode == COMM_TTRIAL) ttrial[i] = buf[m++];
    else
      for (int c = 0; c < 3; c++) vtrial[i][c] = buf[m++];
  }
}

int FixSPAMRK4::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (comm_mode == COMM_IMPULSE)
      for (int c = 0; c < 3; c++) buf[m++] = impulse[i][c];
    else if (comm_mode == COMM_TSUMS)
      for (int c = 0; c < 2; c++) buf[m++] = tsums[i][c];
    else
      buf[m++] = heat[i];
  }
  return m;
}

void FixSPAMRK4::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    if (comm_mode == COMM_IMPULSE)
      for (int c = 0; c < 3; c++) impulse[j][c] += buf[m++];
    else if (comm_mode == COMM_TSUMS)
      for (int c = 0; c < 2; c++) tsums[j][c] += buf[m++];
    else
      heat[j] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

void FixSPAMRK4::grow_ghost_arrays()
{
  const int nall = atom->nlocal + atom->nghost;
  if (nall <= nmax_ghost) return;
  nmax_ghost = atom->nmax > nall ? atom->nmax : nall;
  memory->grow(vstart, nmax_ghost, 3, "spam/rk4:vstart");
  memory->grow(vtrial, nmax_ghost, 3, "spam/rk4:vtrial");
  memory->grow(impulse, nmax_ghost, 3, "spam/rk4:impulse");
  memory->grow(heat, nmax_ghost, "spam/rk4:heat");
  memory->grow(tsums, nmax_ghost, 2, "spam/rk4:tsums");
  memory->grow(ttrial, nmax_ghost, "spam/rk4:ttrial");
  memory->grow(tdiag, nmax_ghost, "spam/rk4:tdiag");
  memory->grow(trhs, nmax_ghost, "spam/rk4:trhs");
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
   [7] L_y about the centre of mass (appended for 3d; 0 in 2d), [8] the
   iterations of the last friction step (0 without fluctuations), [9-11]
   the impulse the pair style's walls took up and [12] the work they did
   on the fluid, since the fix was defined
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

  if (n == VEC_FRICTION_ITERATIONS) return iterations_last;
  if (n >= VEC_WALL_IMPULSE_X && n <= VEC_WALL_WORK) return wall_totals[n - VEC_WALL_IMPULSE_X];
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
  return (double) nmax * 14 * sizeof(double) + (double) nmax_ghost * 15 * sizeof(double) +
      (double) friction_pairs.capacity() * sizeof(FrictionPair);
}
