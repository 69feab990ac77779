"""Contact angles of sessile drops on a planar wall, from the particles' SPH density field.

A drop of fluid particles rests on a wall whose surface is the plane y = wall (2d) or z = wall
(3d; the last coordinate is the wall's normal in both).  The density the SPAM sums give at a
point p, rho(p) = sum_i m_i w_h(|p - x_i|) over the fluid particles (the pair style's kernel),
crosses the mid density (rho_l + rho_g)/2 at the drop's interface.  contact_angle():

1. the drop's centre: the centre of mass of its particles (the coordinates along the wall
   unwrapped about it in a periodic box, by the circular mean);
2. the interface: along rays from the centre, the first crossing of the mid density out of
   the liquid (a satellite droplet or a cluster of vapour farther out is not the drop),
   interpolated linearly between samples a tenth of h apart; rays that meet the interface
   closer than `exclude` (default h) to the wall are left out, so that the fit sees the free
   interface, not the layer the wall structures;
3. a circle (2d) or sphere (3d) fitted to the crossings by least squares (the algebraic fit of
   Kasa, refined by Gauss-Newton on the geometric distances);
4. the angle inside the liquid between the wall and the cap's tangent where it meets the wall:
   cos(theta) = (wall - centre_y)/R.

The wall's surface for a lattice wall is half a lattice spacing above its top row of atoms: the
plane where its own smoothed density falls to half (a choice: theta moves by about
d(wall)/(R sin theta) with it).  contact_angle_blocks() averages independent snapshots and gives
the standard error of their mean.
"""
import math
from collections import namedtuple

import numpy as np
from scipy.spatial import cKDTree

from .theory import smoothing_kernel

ContactAngle = namedtuple("ContactAngle", "theta R centre points rho_mid")
BlockAngle = namedtuple("BlockAngle", "theta theta_err n angles")


def unwrap_about_centre(x, length):
    """Coordinates x along a periodic axis of the given length, shifted by whole periods so
    that they gather about their circular mean (the drop's centre along the wall)."""
    phase = 2.0 * math.pi * np.asarray(x, float) / length
    centre = math.atan2(np.mean(np.sin(phase)), np.mean(np.cos(phase))) * length / (2.0 * math.pi)
    return centre + (np.asarray(x, float) - centre + 0.5 * length) % length - 0.5 * length


def sph_density(points, positions, masses, h, dim=2, kernel="lucy"):
    """rho(p) = sum_i m_i w_h(|p - x_i|) at each of the points (n x dim)."""
    points = np.atleast_2d(points)
    tree = cKDTree(positions)
    rho = np.zeros(len(points))
    for k, near in enumerate(tree.query_ball_point(points, h)):
        if near:
            r = np.linalg.norm(positions[near] - points[k], axis=1)
            rho[k] = np.sum(masses[near] * smoothing_kernel(r, h, dim, kernel))
    return rho


def _directions(dim, count):
    """Unit vectors of the rays: count angles over the upper half circle (2d), or a spiral of
    about count points over the upper hemisphere (3d)."""
    if dim == 2:
        phi = np.linspace(0.0, math.pi, count)
        return np.c_[np.cos(phi), np.sin(phi)]
    n = count
    k = np.arange(n) + 0.5
    z = k / n                                    # uniform in cos(polar angle) over (0, 1)
    azimuth = math.pi * (1.0 + 5.0 ** 0.5) * k
    s = np.sqrt(1.0 - z * z)
    return np.c_[s * np.cos(azimuth), s * np.sin(azimuth), z]


def _fit_sphere(points):
    """Centre and radius of the circle or sphere through points (n x d), least squares."""
    A = np.c_[2.0 * points, np.ones(len(points))]
    b = np.sum(points * points, axis=1)
    sol = np.linalg.lstsq(A, b, rcond=None)[0]
    centre = sol[:-1]
    R = math.sqrt(sol[-1] + centre @ centre)
    for _ in range(20):                          # Gauss-Newton on |p - c| - R
        d = points - centre
        dist = np.linalg.norm(d, axis=1)
        J = np.c_[-d / dist[:, None], -np.ones(len(points))]
        step = np.linalg.lstsq(J, -(dist - R), rcond=None)[0]
        centre, R = centre + step[:-1], R + step[-1]
        if np.abs(step).max() < 1e-12 * max(R, 1.0):
            break
    return centre, R


def _first_exit(origin, direction, steps, pos, masses, h, dim, kernel, rho_mid):
    """The distance s along origin + s direction (s sampled at `steps`) where the particles'
    density first falls below rho_mid, interpolated linearly between samples; None if the
    origin is not in the liquid or the density never falls (a satellite droplet or a cluster of
    vapour farther out does not count: the first crossing out of the liquid is taken)."""
    samples = origin + steps[:, None] * direction
    inside = sph_density(samples, pos, masses, h, dim, kernel) >= rho_mid
    if not inside[0] or inside.all():
        return None
    k = int(np.argmin(inside)) - 1           # the last sample before the first one outside
    rho = sph_density(samples[k:k + 2], pos, masses, h, dim, kernel)
    return steps[k] + (rho[0] - rho_mid) / (rho[0] - rho[1]) * (steps[k + 1] - steps[k])


def contact_angle(positions, masses, h, wall, rho_l, rho_g=0.0, dim=2, kernel="lucy",
                  periodic=None, exclude=None, rays=181):
    """The contact angle (degrees) of the drop of particles at `positions` (n x dim) with the
    given masses on the wall surface y = wall (z = wall in 3d), from the rho = (rho_l + rho_g)/2
    contour (see the module's docstring).  periodic: the box lengths of the axes along the wall
    that are periodic (None for an axis that is not); exclude: the distance from the wall within
    which interface points are not fitted (default h).  Returns ContactAngle(theta, R, centre,
    points, rho_mid); theta is nan if the fitted cap does not reach the wall."""
    pos = np.array(positions, float)[:, :dim]
    masses = np.broadcast_to(np.asarray(masses, float), (len(pos),))
    for axis, length in enumerate(periodic or ()):
        if length:
            pos[:, axis] = unwrap_about_centre(pos[:, axis], length)
    exclude = h if exclude is None else exclude
    rho_mid = 0.5 * (rho_l + rho_g)
    centre = np.average(pos, axis=0, weights=masses)
    reach = np.max(np.linalg.norm(pos - centre, axis=1)) + 2.0 * h
    radii = np.arange(0.0, reach, 0.1 * h)
    crossings = []
    for u in _directions(dim, rays):
        r = _first_exit(centre, u, radii, pos, masses, h, dim, kernel, rho_mid)
        if r is None:
            continue
        point = centre + r * u
        if point[-1] - wall > exclude:
            crossings.append(point)
    points = np.array(crossings)
    if len(points) < dim + 2:
        raise ValueError(f"contact_angle: {len(points)} interface points farther than {exclude} "
                         f"from the wall; too few for a fit")
    c, R = _fit_sphere(points)
    cos_theta = (wall - c[-1]) / R
    theta = math.degrees(math.acos(cos_theta)) if abs(cos_theta) <= 1.0 else float("nan")
    return ContactAngle(theta, R, c, points, rho_mid)


def _mean_and_error(values):
    """The mean of independent values and its standard error (nan for one value)."""
    n = len(values)
    err = float(np.std(values, ddof=1) / math.sqrt(n)) if n > 1 else float("nan")
    return float(np.mean(values)), err


def contact_angle_blocks(snapshots, **kw):
    """The mean contact angle of independent snapshots [(positions, masses)] and the standard
    error of the mean (nan for one snapshot); kw as contact_angle()."""
    angles = np.array([contact_angle(p, m, **kw).theta for p, m in snapshots])
    return BlockAngle(*_mean_and_error(angles), len(angles), angles)


def wall_surface(wall_positions, dim=2):
    """The surface of a lattice wall below the fluid: its top layer of atoms plus half the
    spacing between its layers (the normal the last coordinate)."""
    layers = np.unique(np.round(np.asarray(wall_positions, float)[:, dim - 1], 6))
    if len(layers) < 2:
        raise ValueError("wall_surface: the wall has one layer of atoms; its spacing is unknown")
    return layers[-1] + 0.5 * (layers[-1] - layers[-2])


def sessile_drop(positions, types, masses, h, fluid_type=1, wall_type=2, dim=2, kernel="lucy",
                 periodic=None, rho_g=0.0, **kw):
    """contact_angle() of the fluid atoms of one snapshot (positions n x dim, their types, the
    mass of each type {type: mass}) on the wall of the wall_type atoms below them: the wall's
    surface from wall_surface(), rho_l the mean SPH density of the fluid atoms farther than h
    from the wall and from the interface (the liquid the drop holds, its Laplace compression
    included; closer to the wall the fluid's own sum misses the wall's side): first near the
    drop's centre, then, for the final fit, inside the cap the first fit found."""
    positions = np.asarray(positions, float)[:, :dim]
    types = np.asarray(types)
    fluid = positions[types == fluid_type].copy()
    m = float(masses[fluid_type])
    for axis, length in enumerate(periodic or ()):
        if length:
            fluid[:, axis] = unwrap_about_centre(fluid[:, axis], length)
    wall = wall_surface(positions[types == wall_type], dim)
    centre = fluid.mean(axis=0)
    radius = np.sqrt(np.max(np.sum((fluid - centre) ** 2, axis=1)))
    core = fluid[(np.linalg.norm(fluid - centre, axis=1) < radius / 3.0) & (fluid[:, -1] > wall + h)]
    if len(core) == 0:
        raise ValueError("sessile_drop: no fluid atom farther than h from the wall near the "
                         "drop's centre; the drop is too flat for its liquid density")
    masses_f = np.full(len(fluid), m)
    rho_l = float(np.mean(sph_density(core, fluid, masses_f, h, dim, kernel)))
    first = contact_angle(fluid, m, h, wall, rho_l, rho_g, dim, kernel, **kw)
    depth = first.R - np.linalg.norm(fluid - first.centre, axis=1)
    bulk = fluid[(depth > h) & (fluid[:, -1] > wall + h)]
    if len(bulk):
        rho_l = float(np.mean(sph_density(bulk, fluid, masses_f, h, dim, kernel)))
    return contact_angle(fluid, m, h, wall, rho_l, rho_g, dim, kernel, **kw), wall, rho_l


SnapshotAngle = namedtuple("SnapshotAngle", "step angle wall rho_l")
SnapshotAngle.__doc__ = """One snapshot's contact angle: its timestep, the ContactAngle, the
wall's surface and the drop's liquid density."""


def _dump_snapshots(log, dump, skip):
    """(setup, masses {type: mass}, [(timestep, coords n x dim, types, periodic lengths along
    the wall)]) of a dump of the wall examples (columns id type x y [z]) after the first skip."""
    from .lammpsio import read_dump, read_setup
    setup = read_setup(log)
    dim = setup.dimension
    masses = {int(t): m for t, m in setup.masses.items() if t != "*"}
    snaps = [(snap.timestep, np.column_stack([snap[c] for c in "xyz"[:dim]]), snap["type"],
              [hi - lo for lo, hi in snap.box[:dim - 1, :2]]) for snap in read_dump(dump)[skip:]]
    return setup, masses, snaps


def snapshot_angles(log, dump, fluid_type=1, wall_type=2, skip=0):
    """sessile_drop() of every snapshot of a dump of the sessile drop examples (columns id type
    x y [z]) after the first `skip`, with h, the kernel, the dimension and the masses from the
    run's log: a list of SnapshotAngle."""
    setup, masses, snaps = _dump_snapshots(log, dump, skip)
    out = []
    for step, coords, types, lengths in snaps:
        res, wall, rho_l = sessile_drop(coords, types, masses, setup.h, fluid_type, wall_type,
                                        setup.dimension, setup.kernel or "lucy", periodic=lengths)
        out.append(SnapshotAngle(step, res, wall, rho_l))
    return out


def snapshot_bridges(log, dump, fluid_type=1, wall_type=2, skip=0):
    """bridge() of every snapshot of a dump of examples/sheared_drop (columns id type x y) after
    the first `skip`, with h, the kernel and the masses from the run's log: [(step, BridgeAngles)]."""
    setup, masses, snaps = _dump_snapshots(log, dump, skip)
    if setup.dimension != 2:
        raise ValueError("snapshot_bridges: the bridge analysis is for 2d runs")
    return [(step, bridge(coords, types, masses, setup.h, fluid_type, wall_type,
                          setup.kernel or "lucy", periodic=lengths[0]))
            for step, coords, types, lengths in snaps]


def wall_mass_density(wall_positions, mass, lengths):
    """The mass density of a lattice wall (atoms of one mass, positions n x dim, its normal
    the last coordinate) spanning the periodic lengths along it: its mass over its volume, the
    layers' count times their spacing (so that the wall's surface is half a spacing beyond its
    top layer, as wall_surface says)."""
    p = np.asarray(wall_positions, float)
    layers = np.unique(np.round(p[:, -1], 6))
    spacing = float(np.median(np.diff(layers))) if layers.size > 1 else float("nan")
    return len(p) * mass / (float(np.prod(lengths)) * layers.size * spacing)


BridgeAngles = namedtuple("BridgeAngles", "advancing receding angles sides walls rho_l")
BridgeAngles.__doc__ = """The dynamic contact angles (degrees) of a 2d liquid bridge between two
walls sheared by the top wall moving at +x and the bottom one at -x: advancing = (bottom right,
top left), receding = (bottom left, top right), where the contact lines move over the walls
(in the walls' frames) out of and into the liquid; angles = {(wall, side): theta}; sides =
{side: (a, b, c)}, each meniscus x = a + b s + c s^2 with s = y - (its walls' mid height);
walls = (bottom, top) surfaces; rho_l the bridge's liquid density."""


def _meniscus_points(pos, masses, h, kernel, rho_mid, centre, heights, sign):
    """Where rho falls to rho_mid along horizontal lines from the centre's x at each height,
    towards +x (sign 1) or -x (sign -1): the meniscus as (x, y) points."""
    reach = np.max(np.abs(pos[:, 0] - centre)) + 2.0 * h
    dx = np.arange(0.0, reach, 0.1 * h)
    points = []
    for y in heights:
        r = _first_exit(np.array([centre, y]), np.array([sign, 0.0]), dx, pos, masses, h, 2, kernel,
                        rho_mid)
        if r is not None:
            points.append((centre + sign * r, y))
    return np.array(points)


def _bridge_centre(pos, mid, h):
    """The x of a bridge's middle: the median x of the particles within h of the walls' mid
    height (single atoms on the walls beside the bridge do not move it)."""
    band = np.abs(pos[:, 1] - mid) < h
    if not band.any():
        raise ValueError("bridge: no fluid at the walls' mid height; the fluid does not bridge the walls")
    return float(np.median(pos[band, 0]))


def bridge_angles(positions, masses, h, walls, rho_l, rho_g=0.0, kernel="lucy", periodic=None,
                  exclude=None, lines=41):
    """The contact angles of a 2d liquid bridge of particles at `positions` (n x 2) between the
    wall surfaces walls = (bottom, top): on `lines` heights between bottom + exclude and top -
    exclude (default h), the rho = (rho_l + rho_g)/2 crossings on either side of the bridge's
    centre; each side's meniscus fitted by x = a + b s + c s^2 (s from the walls' mid height; a
    circle's arc to second order, and the shape a weakly sheared meniscus takes); the angle inside
    the liquid between each wall and the fit's tangent where it meets the wall.  periodic: the
    box length along x if periodic.  Returns BridgeAngles."""
    pos = np.array(positions, float)[:, :2]
    masses = np.broadcast_to(np.asarray(masses, float), (len(pos),))
    if periodic:
        pos[:, 0] = unwrap_about_centre(pos[:, 0], periodic)
    bottom, top = walls
    exclude = h if exclude is None else exclude
    if top - bottom <= 2.0 * exclude:
        raise ValueError(f"bridge_angles: the walls {bottom} and {top} are closer than twice "
                         f"exclude = {exclude}: no free meniscus to fit")
    rho_mid = 0.5 * (rho_l + rho_g)
    mid = 0.5 * (bottom + top)
    heights = np.linspace(bottom + exclude, top - exclude, lines)
    centre = _bridge_centre(pos, mid, h)
    angles, sides = {}, {}
    for side, sign in (("right", 1.0), ("left", -1.0)):
        pts = _meniscus_points(pos, masses, h, kernel, rho_mid, centre, heights, sign)
        if len(pts) < 4:
            raise ValueError(f"bridge_angles: {len(pts)} points on the {side} meniscus; the fluid "
                             f"does not bridge the walls")
        c, b, a = np.polyfit(pts[:, 1] - mid, pts[:, 0], 2)
        sides[side] = (a, b, c)
        for wall, y, up in (("bottom", bottom, 1.0), ("top", top, -1.0)):
            slope = b + 2.0 * c * (y - mid)               # dx/dy of the meniscus at the wall
            # the liquid lies at -sign of the meniscus; the tangent leaves the wall by up
            tangent = np.array([up * slope, up])
            angles[(wall, side)] = math.degrees(math.acos(-sign * tangent[0] / np.hypot(*tangent)))
    return BridgeAngles((angles[("bottom", "right")], angles[("top", "left")]),
                        (angles[("bottom", "left")], angles[("top", "right")]), angles, sides,
                        (bottom, top), rho_l)


def bridge(positions, types, masses, h, fluid_type=1, wall_type=2, kernel="lucy", periodic=None,
           rho_g=0.0, **kw):
    """bridge_angles() of the fluid atoms of one 2d snapshot between the walls of the wall_type
    atoms below and above the fluid (their surfaces half a spacing beyond their rows next to it);
    rho_l the mean SPH density of the fluid farther than h from the walls within a quarter of
    the bridge's width (at mid height) of its middle."""
    positions = np.asarray(positions, float)[:, :2]
    types = np.asarray(types)
    fluid = positions[types == fluid_type].copy()
    if periodic:
        fluid[:, 0] = unwrap_about_centre(fluid[:, 0], periodic)
    wall = positions[types == wall_type]
    middle = float(np.mean(fluid[:, 1]))
    below, above = wall[wall[:, 1] < middle], wall[wall[:, 1] > middle]
    if len(below) == 0 or len(above) == 0:
        raise ValueError("bridge: the fluid needs a wall below and a wall above it")
    bottom = wall_surface(below)
    top = -wall_surface(-above)                             # the upper wall, seen from below
    m = float(masses[fluid_type])
    masses_f = np.full(len(fluid), m)
    mid = 0.5 * (bottom + top)
    cx = _bridge_centre(fluid, mid, h)
    band = fluid[np.abs(fluid[:, 1] - mid) < h, 0]
    core = fluid[(np.abs(fluid[:, 0] - cx) < 0.25 * np.ptp(band))
                 & (fluid[:, 1] > bottom + h) & (fluid[:, 1] < top - h)]
    if len(core) == 0:
        raise ValueError("bridge: no fluid atom farther than h from both walls")
    rho_l = float(np.mean(sph_density(core, fluid, masses_f, h, 2, kernel)))
    return bridge_angles(fluid, m, h, (bottom, top), rho_l, rho_g, kernel, **kw)


def _main(argv=None):
    """python3 -m spam_analysis.wetting LOG DUMP: the contact angle of each snapshot of a dump
    of the sessile drop examples (columns id type x y [z]), h, the kernel, the dimension and
    the masses from the run's log; then the mean and its standard error.  With --bridge, the
    advancing and receding angles of the sheared bridge of examples/sheared_drop."""
    import argparse
    p = argparse.ArgumentParser(prog="python3 -m spam_analysis.wetting", description=_main.__doc__)
    p.add_argument("log")
    p.add_argument("dump")
    p.add_argument("--fluid-type", type=int, default=1)
    p.add_argument("--wall-type", type=int, default=2)
    p.add_argument("--skip", type=int, default=0, help="snapshots to leave out at the start")
    p.add_argument("--bridge", action="store_true",
                   help="a 2d bridge between two walls sheared at +x (top) and -x (bottom), as in "
                        "examples/sheared_drop: its advancing and receding angles")
    args = p.parse_args(argv)
    if args.bridge:
        _print_bridges(snapshot_bridges(args.log, args.dump, args.fluid_type, args.wall_type, args.skip))
        return
    snaps = snapshot_angles(args.log, args.dump, args.fluid_type, args.wall_type, args.skip)
    for s in snaps:
        print(f"step {s.step}: theta = {s.angle.theta:.2f} degrees, R = {s.angle.R:.2f}, wall at "
              f"{s.wall:.3f}, rho_l = {s.rho_l:.4f}, {len(s.angle.points)} interface points")
    mean, err = _mean_and_error([s.angle.theta for s in snaps])
    print(f"contact angle: {mean:.2f} +- {err:.2f} degrees ({len(snaps)} snapshots)")


def _print_bridges(bridges):
    for step, b in bridges:
        print(f"step {step}: advancing {b.advancing[0]:.2f} (bottom right) {b.advancing[1]:.2f} (top left), "
              f"receding {b.receding[0]:.2f} (bottom left) {b.receding[1]:.2f} (top right) degrees; walls at "
              f"{b.walls[0]:.3f} and {b.walls[1]:.3f}, rho_l = {b.rho_l:.4f}")
    for name in ("advancing", "receding"):
        mean, err = _mean_and_error([a for _, b in bridges for a in getattr(b, name)])
        print(f"{name} angle: {mean:.2f} +- {err:.2f} degrees ({len(bridges)} snapshots, both walls)")


if __name__ == "__main__":
    _main()
