"""An independent computation of the Arm-Tool-Toy environment (core/src/env/tool_use.rs),
in plain Python (standard library only), from the facts of Forestier, Portelas, Mollard &
Oudeyer (JMLR 2022, arXiv 1708.02190) and their published 2-D simulation (docs/tool-use.md).

    python3 tests/oracles/tool_use_oracle.py          # checks tests/fixtures/tool_use_cases.json
    python3 tests/oracles/tool_use_oracle.py --write  # rewrites the outcomes of its commands

The fixture's commands: 4 uniform ones and 6 found by a search, whose outcomes were also
computed by the authors' own simulation (run outside this repository, docs/tool-use.md:
the largest difference from this oracle was 7.2e-16), one with moving distractors (its
normal draws stored with it), and 8 found by search_commands (grasping a stick, moving a toy).
The core's test `env::tool_use::tests::native_results_equal_an_independent_computation`
reads the same file.

Facts implemented:
* Motor command m in [-1,1]^20, basis-major: m[4b + j] is the weight of radial
  basis b (b = 0..4) for trajectory j (j = 0,1,2 the arm's joints, j = 3 the
  gripper).  Trajectory at step t = 0..49:
      u_j(t) = clip( sum_b m[4b+j] * exp(-(t - 9 - 10 b)^2 / 50), -1, 1 ).
* Every episode starts from rest: gripper g = 0 (so the gripper "change" at
  step 0 is +-0.5, never 1); stick 1 handle (-0.75, 0.25), angle 0.75 (units of
  pi); stick 2 handle (0.75, 0.25), angle 0.25; a stick's end is
  handle + 0.5 (cos(pi a), sin(pi a)).
* Toys: magnet-1 (-0.3, 1.1) (moved by stick 1's end, tolerance 0.01),
  magnet-2 (-0.5, 1.5), magnet-3 (-0.3, 1.5) (never move), scratch-1 (0.3, 1.1)
  (moved by stick 2's end, tolerance 0.01), scratch-2 (0.3, 1.5),
  scratch-3 (0.5, 1.5) (never move).  Cat (-0.1, 1.1), dog (0.1, 1.1).
  Static objects (-0.7, 1.1), (-0.5, 1.1), (0.5, 1.1), (0.7, 1.1).
* At each step t = 0..49, with u = u(t):
  1. Arm: a0 = 0.5 + u0, a1 = a0 + u1, a2 = a1 + u2;
     hand = sum_i l_i (cos(pi a_i), sin(pi a_i)), l = (0.5, 0.3, 0.2).
  2. Gripper: new = 1 if u3 >= 0 else -1; change = (g - new)/2; g = new;
     hand_angle = mod(a2 + 1, 2) - 1, mod into [0, 2) (Python's %).
  3. Stick 1, then stick 2 (if / else on "held"):
       not held: if change == 1 (exact; closing, g from 1 to -1) and
                 |hand - handle|^2 < 0.03^2 (strict): handle = hand,
                 angle = hand_angle, end recomputed, held = True.
       held:     if change == 0: handle = hand, angle = hand_angle, end
                 recomputed; else held = False (stick stays where let go).
  4. magnet-1: if it has moved already, or |end1 - magnet1|^2 < 0.01^2
     (strict): magnet1 = end1 (and it has moved).  scratch-1: the same with
     stick 2's end.
  5. Distractors (only when cat_dog_steps is given): cat += 0.1 * z, dog +=
     0.1 * z, draw order cat x, cat y, dog x, dog y; the tuple
     cat_dog_steps[t] = (zcx, zcy, zdx, zdy) is used at step t.
  6. If t % 10 == 0 (t = 0, 10, 20, 30, 40): observe 31 values
     hand x, y, g, stick-1 end x, y, stick-2 end x, y, magnet-1..3 x, y,
     scratch-1..3 x, y, cat x, y, dog x, y, static-1..4 x, y.
  s = the 5 observations concatenated, point-major: s[31 p + i], 155 values.
"""

import json
import math
import os
import random
import sys

N_STEPS = 50
N_BASES = 5
N_DIMS = 4
ARM_LENGTHS = (0.5, 0.3, 0.2)
STICK_LENGTH = 0.5
HANDLE_TOL_SQ = 0.03 ** 2
TOY_TOL_SQ = 0.01 ** 2
OBS_STEPS = (0, 10, 20, 30, 40)
OBS_DIM = 31
S_DIM = OBS_DIM * len(OBS_STEPS)  # 155

STICK1_HANDLE0 = (-0.75, 0.25)
STICK1_ANGLE0 = 0.75
STICK2_HANDLE0 = (0.75, 0.25)
STICK2_ANGLE0 = 0.25
MAGNET1_0 = (-0.3, 1.1)
MAGNET2 = (-0.5, 1.5)
MAGNET3 = (-0.3, 1.5)
SCRATCH1_0 = (0.3, 1.1)
SCRATCH2 = (0.3, 1.5)
SCRATCH3 = (0.5, 1.5)
CAT0 = (-0.1, 1.1)
DOG0 = (0.1, 1.1)
STATICS = ((-0.7, 1.1), (-0.5, 1.1), (0.5, 1.1), (0.7, 1.1))

# Basis values exp(-(t - 9 - 10 b)^2 / 50), precomputed.
BASIS = [[math.exp(-((t - 9 - 10 * b) ** 2) / 50.0) for b in range(N_BASES)]
         for t in range(N_STEPS)]


def clip(x, lo=-1.0, hi=1.0):
    return lo if x < lo else (hi if x > hi else x)


def trajectory(m):
    """50 x 4 list: u_j(t) = clip(sum_b m[4b+j] * basis_b(t), -1, 1)."""
    if len(m) != N_BASES * N_DIMS:
        raise ValueError("m must have 20 values")
    traj = []
    for t in range(N_STEPS):
        row = []
        for j in range(N_DIMS):
            acc = 0.0
            for b in range(N_BASES):
                acc += m[N_DIMS * b + j] * BASIS[t][b]
            row.append(clip(acc))
        traj.append(row)
    return traj


def stick_end(handle, angle):
    return (handle[0] + STICK_LENGTH * math.cos(math.pi * angle),
            handle[1] + STICK_LENGTH * math.sin(math.pi * angle))


def dist_sq(p, q):
    dx = p[0] - q[0]
    dy = p[1] - q[1]
    return dx * dx + dy * dy


class _Stick:
    def __init__(self, handle, angle):
        self.handle = handle
        self.angle = angle
        self.end = stick_end(handle, angle)
        self.held = False
        self.ever_held = False

    def update(self, hand, hand_angle, change):
        if not self.held:
            if change == 1 and dist_sq(hand, self.handle) < HANDLE_TOL_SQ:
                self.handle = hand
                self.angle = hand_angle
                self.end = stick_end(hand, hand_angle)
                self.held = True
                self.ever_held = True
        else:
            if change == 0:
                self.handle = hand
                self.angle = hand_angle
                self.end = stick_end(hand, hand_angle)
            else:
                self.held = False


class _Toy:
    def __init__(self, pos):
        self.pos = pos
        self.moved = False
        self.min_dsq = float("inf")  # smallest |end - toy|^2 seen (search aid)

    def update(self, end):
        d = dist_sq(end, self.pos)
        if d < self.min_dsq:
            self.min_dsq = d
        if self.moved or dist_sq(end, self.pos) < TOY_TOL_SQ:
            self.pos = end
            self.moved = True


def execute(m, cat_dog_steps=None, return_flags=True):
    """Simulate one episode of motor command m (20 floats in [-1, 1]).

    Returns (s, flags): s is the list of 155 sensory values (point-major,
    s[31 p + i]); flags is a dict with keys "stick1_held", "stick2_held",
    "magnet1_moved", "scratch1_moved" (ever during the episode).
    With return_flags=False only s is returned.
    cat_dog_steps: None (cat and dog stay still) or 50 tuples
    (zcx, zcy, zdx, zdy) of standard-normal draws, used at steps 0..49.
    """
    if cat_dog_steps is not None and len(cat_dog_steps) != N_STEPS:
        raise ValueError("cat_dog_steps must have 50 entries")
    traj = trajectory(m)
    g = 0.0
    stick1 = _Stick(STICK1_HANDLE0, STICK1_ANGLE0)
    stick2 = _Stick(STICK2_HANDLE0, STICK2_ANGLE0)
    magnet1 = _Toy(MAGNET1_0)
    scratch1 = _Toy(SCRATCH1_0)
    cat = CAT0
    dog = DOG0
    pi = math.pi
    s = []
    for t in range(N_STEPS):
        u = traj[t]
        # 1. arm
        a0 = 0.5 + u[0]
        a1 = a0 + u[1]
        a2 = a1 + u[2]
        hx = (ARM_LENGTHS[0] * math.cos(pi * a0) + ARM_LENGTHS[1] * math.cos(pi * a1)
              + ARM_LENGTHS[2] * math.cos(pi * a2))
        hy = (ARM_LENGTHS[0] * math.sin(pi * a0) + ARM_LENGTHS[1] * math.sin(pi * a1)
              + ARM_LENGTHS[2] * math.sin(pi * a2))
        hand = (hx, hy)
        # 2. gripper
        new = 1.0 if u[3] >= 0 else -1.0
        change = (g - new) / 2.0
        g = new
        hand_angle = ((a2 + 1.0) % 2.0) - 1.0
        # 3. sticks
        stick1.update(hand, hand_angle, change)
        stick2.update(hand, hand_angle, change)
        # 4. toys
        magnet1.update(stick1.end)
        scratch1.update(stick2.end)
        # 5. distractors
        if cat_dog_steps is not None:
            zcx, zcy, zdx, zdy = cat_dog_steps[t]
            cat = (cat[0] + 0.1 * zcx, cat[1] + 0.1 * zcy)
            dog = (dog[0] + 0.1 * zdx, dog[1] + 0.1 * zdy)
        # 6. observation
        if t == OBS_STEPS[-1]:
            min_dsq_obs = (magnet1.min_dsq, scratch1.min_dsq)
        if t % 10 == 0:
            obs = [hx, hy, g,
                   stick1.end[0], stick1.end[1], stick2.end[0], stick2.end[1],
                   magnet1.pos[0], magnet1.pos[1], MAGNET2[0], MAGNET2[1],
                   MAGNET3[0], MAGNET3[1],
                   scratch1.pos[0], scratch1.pos[1], SCRATCH2[0], SCRATCH2[1],
                   SCRATCH3[0], SCRATCH3[1],
                   cat[0], cat[1], dog[0], dog[1]]
            for st in STATICS:
                obs.extend(st)
            assert len(obs) == OBS_DIM
            s.extend(obs)
    assert len(s) == S_DIM
    flags = {
        "stick1_held": stick1.ever_held,
        "stick2_held": stick2.ever_held,
        "magnet1_moved": magnet1.moved,
        "scratch1_moved": scratch1.moved,
    }
    if return_flags == "search":
        return s, flags, min_dsq_obs[0], min_dsq_obs[1]
    if return_flags:
        return s, flags
    return s


_REST = execute([0.0] * 20)


def default_commands():
    cmds = [[0.0] * 20, [0.5] * 20]
    for k in range(1, 5):
        cmds.append([math.sin(1.7 * i + k) for i in range(20)])
    return cmds


SEARCH_TARGETS = ("stick1_held", "magnet1_moved", "stick2_held", "scratch1_moved")


# index within an observation of the x coordinate of each search target's object
_TARGET_X = {"stick1_held": 3, "stick2_held": 5, "magnet1_moved": 7, "scratch1_moved": 13}


def _visible_flags(s, flags):
    """flags restricted to events visible in s: the object's position at the
    last observed point (t = 40) differs from its position at rest."""
    rest, _ = _REST
    last = S_DIM - OBS_DIM
    out = {}
    for k, i in _TARGET_X.items():
        out[k] = bool(flags[k]) and (s[last + i] != rest[i] or s[last + i + 1] != rest[i + 1])
    return out


def search_commands(max_commands=200000, per_target=2, seed=7):
    """Deterministic search with random.Random(seed) for commands in
    [-1,1]^20 that grasp stick 1, move magnet-1, grasp stick 2, move scratch-1.

    A command counts for a target only when the event is visible in s (the
    stick's end / the toy at the last observed point, t = 40, is not where it
    was at rest), so a toy touched only after step 40 does not count.
    Candidates: while no command grasping stick 1 (resp. 2) is known, or with
    probability 1/4, uniform in [-1,1]^20.  Otherwise a hill climb, per toy
    not yet found twice (chosen in turn): a Gaussian perturbation (sigma drawn
    from 0.01, 0.03, 0.1, 0.3, result clipped to [-1,1]) of the incumbent, the
    command that grasped the toy's stick with the smallest squared distance
    between that stick's end and the toy over steps 0..40; a candidate
    replaces the incumbent when it grasps that stick with a distance no larger.
    Returns (found, counts): found[target] = up to per_target commands;
    counts[target] = commands tried when the first was found (None if never),
    counts["total"] = commands tried altogether.
    """
    rng = random.Random(seed)
    found = {k: [] for k in SEARCH_TARGETS}
    first = {k: None for k in SEARCH_TARGETS}
    # toy target -> (stick flag, index of min distance in the result)
    toys = {"magnet1_moved": ("stick1_held", 2), "scratch1_moved": ("stick2_held", 3)}
    incumbent = {k: None for k in toys}  # (score, m)
    n = 0
    turn = 0
    while n < max_commands and any(len(found[k]) < per_target for k in SEARCH_TARGETS):
        open_toys = [k for k in toys if incumbent[k] is not None and len(found[k]) < per_target]
        if not open_toys or rng.random() < 0.25:
            m = [rng.uniform(-1.0, 1.0) for _ in range(20)]
        else:
            k = open_toys[turn % len(open_toys)]
            turn += 1
            sigma = rng.choice((0.01, 0.03, 0.1, 0.3))
            m = [clip(x + rng.gauss(0.0, sigma)) for x in incumbent[k][1]]
        n += 1
        res = execute(m, return_flags="search")
        fl = _visible_flags(res[0], res[1])
        for k in SEARCH_TARGETS:
            if fl[k]:
                if first[k] is None:
                    first[k] = n
                if len(found[k]) < per_target:
                    found[k].append(m)
        for k, (stick, idx) in toys.items():
            if fl[stick]:
                score = 0.0 if fl[k] else res[idx]
                if incumbent[k] is None or score <= incumbent[k][0]:
                    incumbent[k] = (score, m)
    counts = dict(first)
    counts["total"] = n
    return found, counts


FLAG_ALIASES = {
    "stick1_held": ("stick1_held", "stick1_held_ever", "stick1_moved"),
    "stick2_held": ("stick2_held", "stick2_held_ever", "stick2_moved"),
    "magnet1_moved": ("magnet1_moved",),
    "scratch1_moved": ("scratch1_moved",),
}


FIXTURE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "tool_use_cases.json")


def main():
    with open(FIXTURE) as f:
        data = json.load(f)
    worst = 0.0
    for case in data["cases"]:
        s, flags = execute(case["m"], case.get("cat_dog_steps"))
        if "--write" in sys.argv:
            case["s"], case["flags"] = s, flags
            continue
        d = max(abs(a - b) for a, b in zip(s, case["s"]))
        worst = max(worst, d)
        if d > 1e-12 or flags != case["flags"]:
            print(f"{case.get('source')}: differs by {d} (flags {flags} against {case['flags']})")
            sys.exit(1)
    if "--write" in sys.argv:
        with open(FIXTURE, "w") as f:
            json.dump(data, f, indent=1)
        print(f"wrote {len(data['cases'])} cases to {FIXTURE}")
    else:
        print(f"{len(data['cases'])} cases agree (largest difference {worst:.1e})")


if __name__ == "__main__":
    main()
