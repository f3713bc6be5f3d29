#!/usr/bin/env python3
"""The FRS dome knot's first throw, that throw tightened and its tails cut, and an air knot, as
scripted trajectories (exercises/trajectory.h).

    python3 tools/knot_trajectory.py first-throw assets/trajectories/frs-dome-knot-first-throw.yaml
    python3 tools/knot_trajectory.py tightened-throw assets/trajectories/frs-dome-knot-tightened-throw.yaml
    python3 tools/knot_trajectory.py air-knot assets/trajectories/frs-dome-knot-air-knot.yaml
    python3 tools/knot_trajectory.py cut-tails assets/trajectories/frs-dome-knot-cut-tails.yaml
    python3 tools/knot_trajectory.py second-throw-wrap /tmp/second-throw-wrap.yaml   (a probe base)
    python3 tools/knot_trajectory.py second-throw-take /tmp/second-throw-take.yaml   (a probe base)
    python3 tools/knot_trajectory.py long-strand-throw /tmp/long-strand-throw.yaml   (a probe base)
    python3 tools/knot_trajectory.py second-throw /tmp/second-throw.yaml             (a probe base)
    python3 tools/knot_trajectory.py third-throw /tmp/third-throw.yaml               (a probe base)
    python3 tools/knot_trajectory.py locked-double /tmp/locked-double.yaml           (a probe base; more below)

The right needle driver takes the SH-1 needle at mid-arc and pulls the thread 5 mm through the
eyelets, the left driver takes the left tail 3 mm from its end, the right driver stands the long
strand up above its eyelet, and the left driver winds the tail round it: counter-clockwise seen
from above, 2.25 turns at 9 mm, 4 s a turn, spiralling down from z = 112 mm to 98 mm, so that
the wraps stack downwards (the throw's twist; wraps stacked upwards are a plain twist of the two
legs, no knot), and turning with its orbit so that the tail always leaves its jaws towards the
strand (else the tail winds round its own jaws; 3 s a turn wound it so hard against the strand
that the two overlapped by 0.2 mm once the jaws held the thread in their plane). Even so the
settled wraps lie round the jaws and the strand together, which is why a plain pull cannot
tighten them (README, "Exercises", tightening). So the throw ends with the driver turning about
its tip until its jaws point along -x, out of the wraps, which leave a half knot.

The tightened throw finishes the wound throw the way the wraps allow, at 240 segments. The jaws,
which hold the tail's end inside the wraps, turn about the tip to point along +x and are drawn
on through the wraps (the tuck: a double throw), while the right driver leads the strand off.
Then the end is handed over: the jaws open and back out 14 mm, and the end stays through the
wraps (the stiff tail springs as it is let go and the double loses a wrap: a half knot). Thread
runs between the open jaws, so they leave it sideways along +y (lifted or moved along -y they
drag it, and the tail is pulled back out through the wraps), rise, turn to point down across the
tail and take it 3.75 mm from its end. Both legs are then pulled apart along x, low over the
dome, in three 3 s stages; the knot slides down onto the eyelets (34 thread radii after the
second) and closes on them: tight, 13.2 radii, 0.7 mm from the ring, under 11.6 N at most
(rupture 17.4 N; tests/exercises/frs_dome_knot/tightened_throw_test.cpp).

The tails cut goes on from the tightened throw's end: the scissors come down across the tail 6 mm
from the knot (the thread along x between the open blades, their tips 2 mm below it), close and
rise, the left driver lets the cut-off end drop, and the scissors cut the strand 6 mm from the
knot on the other side. The task's knot is not tied yet, so the exercise counts both cuts as
faults (tests/exercises/frs_dome_knot/tightened_throw_test.cpp plays this script).

The air knot goes on from the tightened throw's re-take, at 240 segments, but pulls both legs
apart and up (stages of 3 and 4 s) instead of low along the dome: the knot is lifted 14 mm above
the ring and closes there before the loop through the eyelets draws it down (tight from 32.15 s,
11.4 mm from the ring, then 24 thread radii held; 10.9 N at most;
tests/exercises/frs_dome_knot/air_knot_test.cpp).

The long-strand throw (a probe base) is the tightened throw with the thread pulled 25 mm through
the eyelets, not 5: its tail is 20 mm shorter and its strand 20 mm longer, which the textbook
second throw needs to reach the tail's end (README, "Not done yet").

The second throw (a probe base) goes on from it with the textbook instrument tie: the right winds
the strand once round the left's level jaws, the left turns them down onto the tail's end, takes
it and draws it back up through the wrap: a right-handed throw on the left-handed first, a square
knot, then drawn tight on the eyelets with the hands uncrossed.

The third throw (a probe base) goes on from it with the second's tie mirrored, wound low and small
for the 69 mm of strand left, and the tail taken by the level jaws pushed along their axis: a
left-handed throw, a square knot of three throws, loose; drawn to 18 r so far (README).

The surgeon's knot (probe bases, README "Not done yet"): the double first throw kept through the
hand-over (double-first-throw), drawn down onto the eyelets until it locks across their gap
(locked-double), a right single wound on it as the first throw's winding mirrored in x with the
hands swapped (second-throw-on-double), its end let go in the loop (second-throw-let-go), then
taken again outside it and drawn (second-throw-drawn).

The knot recogniser reads the throw from the thread as it forms; each script is run at the
segments its file's header gives (120, or 240 to tighten: at 120 a knot drawn tight passes
through itself). What it does and does not do yet: README, "Exercises".
"""
import math
import sys

OPEN, CLOSED = 0.6, 0.0   # jaw angles [rad]
DWELL = 0.05              # [s]


def quat(xl, yl, zl):
    """The unit quaternion [w, x, y, z] of the rotation with these columns (right-handed)."""
    m = [[xl[i], yl[i], zl[i]] for i in range(3)]
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = [0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s]
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2
        q = [(m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s]
    elif m[1][1] > m[2][2]:
        s = math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2
        q = [(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s]
    else:
        s = math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2
        q = [(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s]
    n = math.sqrt(sum(c * c for c in q))
    q = [c / n for c in q]
    return [-c for c in q] if q[0] < 0 else q


def qmul(a, b):
    """The product of quaternions [w, x, y, z]: b's rotation, then a's."""
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def qconj(q):
    return (q[0], -q[1], -q[2], -q[3])


def qpow(q, f):
    """The rotation of unit quaternion q, f times its angle about the same axis."""
    w = max(-1.0, min(1.0, q[0]))
    half = math.acos(w)
    s = math.sqrt(max(1e-16, 1 - w * w))
    return (math.cos(f * half),) + tuple(math.sin(f * half) * c / s for c in q[1:])


def rotate(q, v):
    """v rotated by unit quaternion q."""
    p = qmul(qmul(q, (0.0,) + tuple(v)), qconj(q))
    return p[1:]


def along(p, d, f):
    """p + f d."""
    return tuple(p[i] + f * d[i] for i in range(3))


def closed_on(tr, others, pos):
    """tr comes down onto pos in 0.6 s and closes its jaws there while the others wait."""
    tr.move(0.6, pos=pos)
    tr.move(0.2, jaw=CLOSED)
    tr.move(0.2)
    for o in others:
        o.hold(tr.t)


def moved_together(tracks, dt, d):
    """Each track's tip moved by d [m] in dt [s], as one hand."""
    for tr in tracks:
        tr.move(dt, pos=along(tr.pos, d, 1.0))


def jaws_down_holding_wire_along_y():
    """Jaws pointing down (local x = -z), opening along x: a needle's wire along y lies across them."""
    return quat((0, 0, -1), (0, 1, 0), (1, 0, 0))


def jaws_down_holding_thread_along(th):
    """Jaws pointing down, a thread held across them along (cos th, sin th, 0)."""
    c, s = math.cos(th), math.sin(th)
    return quat((0, 0, -1), (c, s, 0), (s, -c, 0))


class Track:
    """One instrument's keys. A move ends with a short dwell, so the spline rests at its arrival."""

    def __init__(self, name, pos, q, jaw):
        self.name, self.keys = name, []
        self.pos, self.q, self.jaw, self.t = list(pos), q, jaw, 0.0
        self.key()

    def key(self):
        self.keys.append((self.t, list(self.pos), self.q, self.jaw))

    def move(self, dt, pos=None, q=None, jaw=None, stop=True):
        self.t += dt
        if pos is not None:
            self.pos = list(pos)
        if q is not None:
            self.q = q
        if jaw is not None:
            self.jaw = jaw
        self.key()
        if stop:
            self.t += DWELL
            self.key()

    def hold(self, until):
        """Rests until `until`: two keys, so the spline leaves the second gently."""
        if until > self.t + DWELL + 1e-9:
            self.t = until - DWELL
            self.key()
        if until > self.t + 1e-9:
            self.t = until
            self.key()

    def check_speed(self, limit=0.45):
        for a, b in zip(self.keys, self.keys[1:]):
            v = math.dist(a[1], b[1]) / (b[0] - a[0])
            if v > limit:
                sys.exit(f"{self.name}: {v:.2f} m/s between {a[0]:.3f} and {b[0]:.3f} s, over {limit} m/s")


def wound_first_throw(pull=0.005, grip=0.003):
    """Steps 1-4 of the first throw: the tail wound round the strand, the jaws still in the wraps.
    `pull` is the thread pulled through the eyelets [m]: what it adds to the strand the tail loses;
    `grip` is where the left takes the tail, from its end [m]."""
    end = -0.075 + pull          # the left end after the pull (the thread starts 15 cm along x)
    strand = (0.0116, 0.0)       # above the right eyelet: the long strand stands up from it
    rho, turns, z0, z1, period = 0.009, 2.25, 0.112, 0.098, 4.0   # period: s a turn
    swage_z = 0.155
    right = Track("right_driver", (0.082, 0.007, 0.105), jaws_down_holding_wire_along_y(), OPEN)
    left = Track("left_driver", (end + grip, 0.0, 0.105), jaws_down_holding_thread_along(0.0), OPEN)
    scissors = Track("scissors", (0.0, -0.05, 0.15), jaws_down_holding_thread_along(0.0), OPEN)
    # 1. the needle at mid-arc (the swage 7 mm from the grip in -x and -y), the thread pulled
    right.move(0.5, pos=(0.082, 0.007, 0.0893))
    right.move(0.2, jaw=CLOSED)
    right.move(0.2)
    right.move(0.8, pos=(0.082 + pull, 0.007, 0.0913))
    # 2. the left tail, 3 mm from its end (the tail sags to the eyelet's bottom: 87 mm)
    left.hold(right.t)
    left.move(0.4, pos=(end + grip, 0.0, 0.0865))
    left.move(0.2, jaw=CLOSED)
    left.move(0.2)
    right.hold(left.t)
    # 3. the long strand stood up above its eyelet, the tail brought round to the near side of it
    right.move(1.2, pos=(strand[0] + 0.007, strand[1] + 0.007, swage_z), stop=False)
    left.move(1.2, pos=(strand[0] - rho, 0.0, z0))
    right.hold(left.t)
    # 4. the tail wound round the strand, spiralling down
    n = int(turns * 12)
    for k in range(1, n + 1):
        a = math.pi + 2 * math.pi * k / 12
        f = k / n
        left.move(period / 12, pos=(strand[0] + rho * math.cos(a), strand[1] + rho * math.sin(a), z0 + (z1 - z0) * f),
                  q=jaws_down_holding_thread_along(a - math.pi), stop=(k == n))
    right.hold(left.t)
    return [left, right, scissors]


def first_throw():
    left, right, scissors = wound_first_throw()
    # 5. the jaws turned about the tip out of the wraps, to point along -x
    left.move(1.5, q=quat((-1, 0, 0), (0, 1, 0), (0, 0, -1)))
    right.hold(left.t)
    scissors.hold(left.t)
    return [left, right, scissors]


def tucked_first_throw(pull=0.005, grip=0.003):
    """Steps 1-5: the first throw wound, then tucked: the jaws turned about the tip to point along
    +x, so that they go on through the wraps, and drawn on through them with the tail's end while
    the strand is led off (a left double throw while the jaws hold the end)."""
    left, right, scissors = wound_first_throw(pull, grip)
    left.move(1.5, q=(1.0, 0.0, 0.0, 0.0))
    right.hold(left.t)
    left.move(2.1, pos=(0.0205, -0.009, 0.098))
    right.move(2.1, pos=(-0.015, 0.007, 0.137))
    scissors.hold(left.t)
    return left, right, scissors


def retaken_throw(pull=0.005, take=(0.0172, 0.0027, 0.0895), across=0.922):
    """The first throw tucked, handed over and its tail taken again (steps 1-7). `take`: where the
    jaws' tip closes on the tail, 2.2 mm below it 3.75 mm from its end, and `across` the tail's
    heading there [rad] (read from the thread at 19.5 s for the shipped pull, 24 s for 25 mm)."""
    left, right, scissors = tucked_first_throw(pull)
    tuck = tuple(left.pos)
    # 6. the hand-over: the jaws let the end go and back out 14 mm, leaving the end through the
    #    wraps (the stiff tail springs and the double throw loses a wrap: a half knot)
    left.move(0.3, jaw=OPEN)
    right.hold(left.t)
    back = (tuck[0] - 0.014, tuck[1], tuck[2])
    left.move(2.0, pos=back)
    right.hold(left.t)
    settled = left.t + 0.3
    for tr in (left, right, scissors):
        tr.hold(settled)
    # 7. clear of the thread that runs between the open jaws: sideways off it along +y (lifting or
    #    moving along -y drags it and pulls the tail out through the wraps), up, a pause, turned
    #    to point down across the tail, then the tail taken 3.75 mm from its end
    aside = (back[0], back[1] + 0.030, back[2])
    left.move(1.5, pos=aside)
    left.move(0.8, pos=(aside[0], aside[1], aside[2] + 0.015))
    left.move(1.0)
    left.move(1.0, q=jaws_down_holding_thread_along(across))
    left.move(1.2, pos=(take[0], take[1], take[2] + 0.010))
    closed_on(left, (right,), take)
    return left, right, scissors


def handed_over_double(take=(0.0244, -0.0104, 0.0958), heading=-0.36):
    """The tuck's double throw kept (README, "Not done yet", the double first throw): the thread
    pulled 0 mm through the eyelets and the tail taken 8 mm from its end, so that the end sticks
    out 7 mm past the left's tip when the tuck stops. Steps:
    6. the right lets the needle go (it rests where it is and anchors the strand), rises 15 mm,
       comes over the end turned to its heading and takes it 4 mm beyond the left's tip (`take`,
       the jaws' tip 2.2 mm below the tail);
    7. the left opens only just past the grasp angle, so that its jaws slide out of the wraps
       (fully open they jam in them and carry the knot along), and backs out 22 mm along -x;
    8. the left, its jaws still part open (closed on the way they take the strand), rises 20 mm,
       comes over the resting needle and takes it where the right held it."""
    left, right, scissors = tucked_first_throw(pull=0.0, grip=0.008)
    needle = tuple(right.pos)
    # 6. the end taken by the right beyond the left's tip
    right.move(0.3, jaw=OPEN)
    right.move(0.8, pos=along(needle, (0, 0, 1), 0.015))
    right.move(1.5, pos=along(take, (0, 0, 1), 0.010), q=jaws_down_holding_thread_along(heading))
    closed_on(right, (left,), take)
    # 7. the left out of the wraps
    left.move(0.3, jaw=0.2)
    left.move(3.0, pos=along(left.pos, (-1, 0, 0), 0.022))
    right.hold(left.t)
    # 8. the left takes the needle
    left.move(1.0, pos=along(left.pos, (0, 0, 1), 0.020))
    left.move(1.5, pos=along(needle, (0, 0, 1), 0.012), q=jaws_down_holding_wire_along_y())
    left.move(0.3, jaw=OPEN)
    closed_on(left, (right, scissors), needle)
    return left, right, scissors


# 9. the double drawn down onto the eyelets, the hands swapped (the right draws the tail along +x,
#    the left the strand along -x), low over the dome: it locks with the eyelets still apart
LOCKING = [(3.0, (-0.045, 0.007, 0.088), (0.040, 0.005, 0.088)),
           (3.0, (-0.065, 0.007, 0.085), (0.055, 0.004, 0.085))]


def locked_double(hold=1.0):
    """The surgeon's knot's double first throw, tied, handed over and locked on the eyelets (a
    probe base for the second throw)."""
    return pulled(handed_over_double(), LOCKING, hold)


def wound_second_throw(tracks, turns=1.6, sink=0.010, strand_x=-0.009):
    """The second throw on the locked double, as the first throw's winding mirrored in x with the
    hands swapped (README, "Not done yet", the second throw on the locked double): the left stands
    the strand up over the knot (the swage 150 mm up, over `strand_x`), the right brings the tail's
    end round outside the orbit, counter-clockwise seen from above, to where the winding must start
    to end on the trainee's side (-y), then winds it round the strand clockwise at 9 mm from 112
    down to 98 mm, `turns` turns, while the swage is lowered `sink` [m] to give the wraps the
    strand they take up (two legs leaving one knot twist round each other as the tail is wound).
    The thread reads the double and a right single (determinant 15) from 44.5 s, the jaws still
    pointing down with the end."""
    left, right, scissors = tracks
    rho, z0, z1, period, swage_z = 0.009, 0.112, 0.098, 4.0, 0.150
    n = int(round(turns * 12))   # twelve moves a turn
    a0 = (2 * math.pi * n / 12 - math.pi / 2) % (2 * math.pi)

    def orbit(a, r=rho):
        return (strand_x + r * math.cos(a), r * math.sin(a))

    # the needle's swage sits 7 mm from the left's grip in -x and -y
    left.move(1.2, pos=(strand_x + 0.007, 0.007, swage_z), stop=False)
    right.move(1.2, pos=orbit(0.0, 2 * rho) + (z0,), q=jaws_down_holding_thread_along(0.0))
    n0 = int(round(a0 / (2 * math.pi) * 12))
    for k in range(1, n0 + 1):
        a = a0 * k / n0
        right.move(period / 12, pos=orbit(a, 2 * rho) + (z0,), q=jaws_down_holding_thread_along(a), stop=False)
    right.move(0.8, pos=orbit(a0) + (z0,), q=jaws_down_holding_thread_along(a0))
    left.hold(right.t)
    lz = left.pos[2]
    for k in range(1, n + 1):
        a = a0 - 2 * math.pi * k / 12
        f = k / n
        right.move(period / 12, pos=orbit(a) + (z0 + (z1 - z0) * f,), q=jaws_down_holding_thread_along(a), stop=(k == n))
        left.move(period / 12, pos=(left.pos[0], left.pos[1], lz - sink * f), stop=(k == n))
    scissors.hold(right.t)
    return left, right, scissors


def let_go_in_the_loop(tracks, slack=(-0.008, 0.0, -0.016)):
    """The second throw's end let go inside its loop, the jaws still pointing down as they wound
    it (README, "Not done yet"; every pull with the jaws holding the end in the loop closes the
    loop round them and loads them, and the first throw's tuck, the jaws turned to point along the
    orbit's tangent, puts the driver's shaft through the loop so that the end springs out of it
    when let go): the strand slackened (the left 8 mm towards the knot and 16 mm down), the jaws
    opened and lifted 15 mm off the end. The loop stays on the tail with the end through it.
    `slack`: the left's move [m]."""
    left, right, scissors = tracks
    left.move(1.5, pos=along(left.pos, slack, 1.0))
    right.hold(left.t)
    right.move(0.3, jaw=OPEN)
    right.move(1.5, pos=along(right.pos, (0, 0, 1), 0.015))
    end = right.t + 0.5
    for tr in (left, right, scissors):
        tr.hold(end)
    return left, right, scissors


def retaken_end(tracks, take, heading):
    """The let-go end taken again outside its loop: the jaws, pointing down across the tail's
    `heading` [rad], come over `take` (their tip 2.2 mm below the tail near its end), pause, come
    down and close."""
    left, right, scissors = tracks
    right.move(1.2, pos=along(take, (0, 0, 1), 0.010), q=jaws_down_holding_thread_along(heading))
    right.move(1.0)
    closed_on(right, (left, scissors), take)
    return left, right, scissors


def second_throw_let_go():
    return let_go_in_the_loop(wound_second_throw(locked_double()))


# the second throw drawn: the needle's strand to +x, the end taken again to -x, low over the dome
# (the twelfth session's draw, whose end lay at (-11, -17, 92) mm when taken)
SECOND_ON_DOUBLE_DRAW = [(3.0, (0.022, 0.007, 0.118), (-0.030, -0.015, 0.100)),
                         (3.0, (0.030, 0.007, 0.112), (-0.040, -0.012, 0.100)),
                         (3.0, (0.042, 0.007, 0.102), (-0.052, -0.008, 0.096)),
                         (3.0, (0.050, 0.006, 0.094), (-0.060, -0.005, 0.093))]


def second_throw_drawn(take=(-0.00987, -0.00660, 0.09220), heading=1.67, stages=SECOND_ON_DOUBLE_DRAW, hold=1.0):
    """The surgeon's knot's first two throws: the second throw on the locked double, its end let go
    in the loop, taken again 0.25 mm from its end (segment 0, 52.20 s) and drawn (a probe base;
    README, "Not done yet": the single is lost at 57 s as the end leaves the loop along the strand)."""
    return pulled(retaken_end(second_throw_let_go(), take, heading), stages, hold)


def pulled(tracks, stages, hold=1.0):
    """Each stage moves both legs at once: (seconds, left tip, right tip); then all is held."""
    left, right, scissors = tracks
    for dt, to_left, to_right in stages:
        left.move(dt, pos=to_left)
        right.move(dt, pos=to_right)
    end = max(left.t, right.t) + hold
    for tr in tracks:
        tr.hold(end)
    return list(tracks)


# 8. the legs pulled apart along x, low over the dome, in three 3 s stages: the knot slides down
#    onto the eyelets, then closes on them (pulled 1 mm further each way it breaks)
TIGHTENING = [(3.0, (0.040, 0.005, 0.092), (-0.045, 0.007, 0.115)),
              (3.0, (0.055, 0.004, 0.092), (-0.065, 0.007, 0.100)),
              (3.0, (0.06095, 0.00315, 0.0903), (-0.07095, 0.007, 0.0949))]


def tightened_throw():
    return pulled(retaken_throw(), TIGHTENING)


def long_strand_throw(hold=1.0):
    """The tightened throw with the thread pulled 25 mm through the eyelets, not 5: the tail 20 mm
    shorter and the strand 20 mm longer, the reach a second throw tied on the left's jaws needs
    (README, "Not done yet"). The same moves, the tail retaken where it lies then, and the legs
    pulled 20 mm further along -x, the last stage 1 mm short of the shipped one each way (the
    whole stage breaks the strand at the swage, 17.5 N at 35.31 s): tight from 34.9 s, 14.6 r,
    0.76 mm from the ring, 10.4 N at most (a probe base)."""
    def moved(stage, left_dx, right_dx):
        dt, l, r = stage
        return dt, (l[0] + left_dx, l[1], l[2]), (r[0] + right_dx, r[1], r[2])
    stages = [moved(st, -0.020, -0.020) for st in TIGHTENING[:-1]] + [moved(TIGHTENING[-1], -0.021, -0.019)]
    return pulled(retaken_throw(pull=0.025, take=(0.01603, 0.00191, 0.08857), across=0.995), stages, hold)


def wound_on_jaws(tracks, tip, sense=-1, behind=0.004, grip=0.023, roll=math.pi / 4, under=None):
    """The textbook instrument tie's wrap (README, "Not done yet"). The left lets the tail go and
    points its jaws along -y with their tip at `tip`; the right, facing them (pointing +y, so that
    its body never sweeps round the left's), circles the left jaws' axis at `grip`, the swage
    `behind` the left's tip [m], through a whole turn and twice the lead: the strand winds once
    round the left jaws. `sense` -1 circles clockwise seen along +y, +1 the other way. `roll` turns
    the needle about the right's axis: pi/4 puts the swage straight inwards from the grip (13 mm
    from the axis at 23 mm), 0 and pi/2 half way between inwards and ahead along the orbit for
    `sense` +1 and -1 (7 mm in, 7 mm ahead). Without `under` the right comes to the orbit's start
    over the jaws; `under` = (x, depth, depth at the start) brings it from x under them and up (for
    sense +1, over them the strand lies on the jaws against the orbit, and dragged over them it
    pulls the first throw off the ring)."""
    left, right, scissors = tracks
    # the needle sits 4 mm behind the right's tip
    centre = (tip[0], tip[1] + behind + 0.004, tip[2])
    knot = (-0.0030, 0.0012, 0.0953)   # where the tightened throw's knot lies (README)
    lead, period = 0.6, 5.0

    def right_pose(a):
        u = (math.cos(a), 0.0, math.sin(a))
        t = (-math.sin(a), 0.0, math.cos(a))
        c, s = math.cos(roll), math.sin(roll)
        y = tuple(c * u[i] + s * t[i] for i in range(3))
        z = tuple(s * u[i] - c * t[i] for i in range(3))
        return along(centre, u, grip), quat((0.0, 1.0, 0.0), y, z)

    # 9. the left lets the tail go, rises, closes and goes over the tail
    left.move(0.3, jaw=OPEN)
    left.move(0.8, pos=(left.pos[0], left.pos[1], left.pos[2] + 0.020))
    left.move(0.3, jaw=CLOSED)
    left.move(1.5, pos=tip, q=quat((0.0, -1.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)))
    # 10. the right to the orbit's start, `lead` short of (or past) the point opposite the knot
    a0 = math.atan2(knot[2] - centre[2], knot[0] - centre[0]) - math.pi - sense * lead
    start, q0 = right_pose(a0)
    if under is None:   # up, over the jaws and down
        right.move(1.2, pos=(-0.030, centre[1], max(0.150, tip[2] + 0.024)), stop=False)
        right.move(1.2, pos=(start[0], centre[1], max(0.158, tip[2] + 0.032)), q=q0, stop=False)
        right.move(0.8, pos=start)
    else:               # under the jaws and up
        x, depth, depth_at_start = under
        right.move(1.2, pos=(x, centre[1], tip[2] - depth), stop=False)
        right.move(1.2, pos=(start[0] + 0.005 * sense, centre[1], tip[2] - depth_at_start), q=q0, stop=False)
        right.move(1.2, pos=start)
    right.hold(left.t)
    left.hold(right.t)
    # 11. round the left jaws
    total = 2 * math.pi + 2 * lead
    n = int(round(12 * total / (2 * math.pi)))
    for k in range(1, n + 1):
        pos, q = right_pose(a0 + sense * total * k / n)
        right.move(period * total / (2 * math.pi) / n, pos=pos, q=q, stop=(k == n))
    left.hold(right.t)
    return [left, right, scissors]


def wrapped_second_throw(behind=0.004):
    """A start of the second throw on the tightened throw, not a throw yet: the wrap with the
    left's tip 34 mm above where the tail lies, 30 mm from the knot and 1.5 mm beyond it."""
    return wound_on_jaws(pulled(retaken_throw(), TIGHTENING, hold=0.0), (0.0299, -0.0178, 0.126), behind=behind)


def tied_second_throw(hold=2.0):
    """The second throw, an instrument tie on the long-strand throw (a probe base; README, "Not done
    yet"): the wrap wound the other way round the left's level jaws 45 mm above the tail, then the
    jaws brought down onto the tail's end pointing down, so that the knot lies behind the wrap (on
    the shafts' side) as the tie needs, and the end drawn back through the wrap. Steps:
    12. both drivers lowered together, the left still level, until its jaws are 16 mm above the
        tail's end (level jaws lowered further reach the dome);
    13. the left turned about the wrap's centre, 6 mm behind its tip, to point down across the
        tail, the right turned with it about that centre: the wrap stays on the jaws;
    14. the jaws opened, lowered 10 mm onto the tail 3.75 mm from its end and closed;
    15. the right taken below the jaws' tip (its leg of the wrap then pulls the wrap towards the
        tip: with the right above it the wrap hitches round the jaws as they rise and the strand
        breaks there, 17.4 N), then the left drawn 25 mm up along its axis while the right draws the
        strand 5 mm out and 3 mm down: the wrap slides off the jaws' tip onto the tail and the end
        comes through it.
    16. the throw tightened, the hands uncrossed as a square knot is drawn: the tail brought back
        over the knot to -x, the strand led off to +x, both drawn apart low over the dome.
    A right-handed single throw on the left-handed first: a square knot (determinant 9) from
    55.0 s, loose (160 thread radii), the first throw 0.75 mm from the ring; drawn tight and
    seated at 62.55 s (14.4 r, 0.67 mm from the ring), 12.5 r and 0.46 mm at the end, 5.2 N at
    most after the first throw's tightening. With the second stage 5 mm higher the knot reads
    tight 1.4 mm from the ring, an air knot (it seats at 0.40 mm after); the last stage run on to
    (-30, 4, 96) and (85, 6, 95) mm breaks the strand (17.7 N)."""
    left, right, scissors = wound_on_jaws(long_strand_throw(hold=0.0), (0.0299, -0.0178, 0.141), sense=+1, roll=0.0,
                                          under=(-0.030, 0.031, 0.026))
    take = (0.0359, -0.0197, 0.0844)   # the jaws' tip, 2.2 mm below the tail 3.75 mm from its end
    behind, standoff = 0.006, 0.010
    level, down = left.q, jaws_down_holding_thread_along(-0.541)   # across the tail's heading
    turn = qmul(down, qconj(level))
    stand = (take[0], take[1], take[2] + standoff)
    wrap = (stand[0], stand[1], stand[2] + behind)
    # 12. both lowered level
    shift = along(along(wrap, rotate(level, (1, 0, 0)), behind), left.pos, -1.0)
    moved_together((left, right), 3.0, shift)
    # 13. turned about the wrap's centre, in two halves
    half = qpow(turn, 0.5)
    arm = along(right.pos, wrap, -1.0)
    left.move(1.0, pos=along(wrap, rotate(qmul(half, level), (1, 0, 0)), behind), q=qmul(half, level), stop=False)
    left.move(1.0, pos=stand, q=down)
    right.move(1.0, pos=along(wrap, rotate(half, arm), 1.0), stop=False)
    right.move(1.0, pos=along(wrap, rotate(turn, arm), 1.0))
    right.hold(left.t)
    # 14. the tail taken
    left.move(0.3, jaw=OPEN)
    left.move(1.0, pos=take)
    left.move(0.2, jaw=CLOSED)
    left.move(0.2)
    right.hold(left.t)
    # 15. the right below the tip, then the end drawn through the wrap
    dx, dy = right.pos[0] - take[0], right.pos[1] - take[1]
    out = (dx / math.hypot(dx, dy), dy / math.hypot(dx, dy), 0.0)   # away from the jaws, level
    right.move(1.5, pos=along(right.pos, (0.0214, -0.004, -0.020), 1.0))
    left.hold(right.t)
    left.move(2.0, pos=along(left.pos, (0, 0, 1), 0.025))
    right.move(2.0, pos=along(along(right.pos, out, 0.005), (0, 0, 1), -0.003))
    # 16. the throw tightened: the tail brought back over the knot to -x, the strand led off to +x,
    #     then both drawn apart low over the dome (the hands uncrossed, as a square knot is drawn)
    return pulled((left, right, scissors), SECOND_TIGHTENING, hold)


SECOND_TIGHTENING = [(3.0, (0.000, 0.003, 0.110), (0.065, 0.000, 0.092)),
                     (3.0, (-0.020, 0.004, 0.095), (0.075, 0.005, 0.093)),
                     (1.5, (-0.025, 0.004, 0.092), (0.078, 0.005, 0.092))]


# 21. the third throw drawn: the tail back over the knot to +x, the strand led off to -x, low over
#     the dome (the second's tightening mirrored), then the strand alone drawn on
THIRD_TIGHTENING = [(3.0, (0.000, 0.003, 0.110), (-0.045, -0.005, 0.100)),
                    (3.0, (0.020, 0.004, 0.095), (-0.055, 0.000, 0.095)),
                    (1.5, (0.025, 0.004, 0.092), (-0.058, 0.000, 0.093)),
                    (4.5, (0.025, 0.004, 0.092), (-0.067, 0.000, 0.091))]


def tied_third_throw(stages=THIRD_TIGHTENING, hold=2.0):
    """The third throw, the second's tie mirrored on the square knot (a probe base; README, "Not done
    yet"): the tail now lies along -x and only 69 mm of strand is left from the knot to the swage,
    so the wrap is wound low (the jaws' tip 22 mm above the knot) and small (the grip circling at
    19 mm), and the jaws take the tail level instead of turning down onto it. Steps:
    17. the wrap, clockwise seen along +y (the second throw's mirror, for a left-handed throw), the
        right coming from +x under the jaws with the needle's swage ahead of its grip;
    18. both drivers lowered together until the left's tip is level with the tail, 3.75 mm from its
        end and 8 mm behind it along the jaws' axis (level jaws open up and down, across the tail);
    19. the jaws opened and pushed on 11 mm along their axis so that the tail lies in their mouth
        (turned down onto it they press it 10 mm down and close on nothing), then closed;
    20. the strand's leg led ahead of and below the jaws' tip, and the jaws drawn back 25 mm along
        their axis: the wrap slides off their tip onto the tail and the end comes through it;
    21. the throw drawn with `stages` (pulled()).
    A left-handed single throw on the square knot (determinant 27) from 81.5 s, loose at 116
    thread radii, the knot lifted 7.2 mm off the ring by the draw; drawn to 18.4 r, 3.7 mm from the
    ring at 1.5 N, and steady there: not tight yet. Drawn further, by every pull tried, the knot
    lies down flat and is misread (a granny of two throws, then none, while the thread's knot stays
    three trefoils, determinant 27 and signature +2; README, "Not done yet")."""
    left, right, scissors = wound_on_jaws(tied_second_throw(hold=0.0), (-0.0192, 0.0039, 0.118), grip=0.019,
                                          roll=math.pi / 2, under=(0.040, 0.011, 0.009))
    take = (-0.0254, 0.0024, 0.0978)   # the tail 3.75 mm from its end as the jaws come to it
    back, past = 0.008, 0.003
    # 18. both lowered beside the tail
    shift = along((take[0], take[1] + back, take[2]), left.pos, -1.0)
    moved_together((left, right), 3.0, shift)
    left.move(0.3, jaw=OPEN)
    right.hold(left.t)
    # 19. pushed on over the tail and closed
    push = (0.0, -(back + past), 0.0)
    moved_together((left, right), 1.0, push)
    left.move(0.2, jaw=CLOSED)
    left.move(0.2)
    right.hold(left.t)
    # 20. the strand led ahead of the tip, the end drawn through the wrap
    right.move(1.5, pos=along(right.pos, (-0.005, -0.012, -0.005), 1.0))
    left.hold(right.t)
    left.move(2.0, pos=along(left.pos, (0, 1, 0), 0.025))
    right.move(2.0, pos=along(right.pos, (0.0, -0.005, -0.003), 1.0))
    return pulled((left, right, scissors), stages, hold)


def second_throw_wrap(behind=0.004):
    """The wrap, then the left opens, ready to take the tail (a probe base)."""
    left, right, scissors = wrapped_second_throw(behind)
    # 12. the left opens, ready to take the tail
    left.move(0.3, jaw=0.4)
    end = left.t + 1.0
    for tr in (left, right, scissors):
        tr.hold(end)
    return [left, right, scissors]


def second_throw_take():
    """The wrap, then the tail taken through the jaws' mouth, not a throw yet (README, "Not done
    yet"): the closed jaws and the right come down together 35 mm, the jaws' tip level with the
    tail and 10 mm short of where it crosses under their axis (jaws brought down onto it press it
    under them), open, are pushed on 12 mm so that the tail enters their mouth, close on it (0.6-0.9
    mm behind their tip) and back out 20 mm through the wrap while the right draws the strand
    15 mm forward. No second throw is read: the wrap still holds three quarters of a turn round
    the jaws' tip, with the 28 mm of tail beyond the grasp inside it along the jaws (the nodes at
    50.45 s), and no move of the jaws draws that end through."""
    left, right, scissors = wrapped_second_throw()
    crossing = (0.0299, -0.0195, 0.0890)   # where the tail crossed under the jaws' axis (probed)
    shift = (crossing[0] - left.pos[0], crossing[1] + 0.010 - left.pos[1], crossing[2] - left.pos[2])
    moved_together((left, right), 1.5, shift)
    left.move(0.3, jaw=0.3)
    right.hold(left.t)
    moved_together((left, right), 1.0, (0.0, -0.012, 0.0))
    left.move(0.3, jaw=CLOSED)
    left.move(0.2)
    right.hold(left.t)
    left.move(2.0, pos=(left.pos[0], left.pos[1] + 0.020, left.pos[2]))
    right.move(2.0, pos=(right.pos[0], right.pos[1] - 0.015, right.pos[2]))
    end = left.t + 1.0
    for tr in (left, right, scissors):
        tr.hold(end)
    return [left, right, scissors]


def cut_tails():
    # 9. both tails cut 6 mm from the knot: the scissors come down across the tail (along x, between
    #    the open blades, their tips 2 mm below it), close and rise; the left lets the cut-off end
    #    drop; then the same across the strand on the other side
    tracks = tightened_throw()
    left, right, scissors = tracks
    down = jaws_down_holding_thread_along(0.0)
    for x, y, z, drop in ((0.0050, 0.0014, 0.0953, True), (-0.0105, 0.0013, 0.0959, False)):
        above = (x, y, z + 0.015)
        scissors.move(1.2, pos=above, q=down)
        scissors.move(0.8, pos=(x, y, z - 0.002))
        scissors.move(0.3, jaw=CLOSED)
        scissors.move(0.3, jaw=OPEN)
        scissors.move(0.8, pos=above)
        if drop:
            left.hold(scissors.t)
            left.move(0.3, jaw=OPEN)
            left.move(0.8, pos=(left.pos[0], left.pos[1], left.pos[2] + 0.020))
            scissors.hold(left.t)
    scissors.move(1.0, pos=(0.0, -0.05, 0.15))
    for tr in tracks:
        tr.hold(scissors.t + 0.5)
    return tracks


def air_knot():
    # 8. the legs pulled apart and up, in stages of 3 and 4 s: the knot closes where it is, above
    #    the eyelets, before the loop through them has drawn it down (the second stage in 3 s, the
    #    knot closed and then read 24 r to the end)
    return pulled(retaken_throw(), [
        (3.0, (0.035, 0.005, 0.115), (-0.040, 0.007, 0.135)),
        (4.0, (0.046, 0.005, 0.126), (-0.056, 0.007, 0.141))], hold=1.5)


# name: (tracks, what they do, the thread's segments they run at)
TRAJECTORIES = {
    "first-throw": (first_throw, "first throw", 120),
    "tightened-throw": (tightened_throw, "first throw handed over and tightened on the eyelets", 240),
    "air-knot": (air_knot, "first throw handed over and tightened in the air", 240),
    "cut-tails": (cut_tails, "first throw tightened on the eyelets, then both tails cut", 240),
    "second-throw-wrap": (second_throw_wrap, "first throw tightened, then a second throw's wrap (a probe base)", 240),
    "second-throw-take": (second_throw_take, "first throw tightened, a second throw's wrap and the tail taken (a probe base)", 240),
    "second-throw": (tied_second_throw, "first throw tightened with a longer strand, then a second throw tied on the left's jaws (a probe base)", 240),
    "third-throw": (tied_third_throw, "square knot tied with a longer strand, then a third throw tied on the left's jaws (a probe base)", 240),
    "double-first-throw": (handed_over_double, "double first throw handed over, the needle taken by the left (a probe base)", 240),
    "locked-double": (locked_double, "double first throw handed over and locked on the eyelets (a probe base)", 240),
    "second-throw-on-double": (lambda: wound_second_throw(locked_double()), "double first throw locked, then a second throw wound on it (a probe base)", 240),
    "second-throw-let-go": (second_throw_let_go, "double first throw locked, a second throw wound on it and its end let go in the loop (a probe base)", 240),
    "second-throw-drawn": (second_throw_drawn, "surgeon's knot's first two throws: a second throw on the locked double, taken again and drawn (a probe base)", 240),
    "long-strand-throw": (long_strand_throw, "first throw tightened with a longer strand and a shorter tail (a probe base)", 240),
}


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in TRAJECTORIES:
        sys.exit("usage: knot_trajectory.py " + "|".join(TRAJECTORIES) + " OUT.yaml")
    make, what, segments = TRAJECTORIES[sys.argv[1]]
    tracks = make()
    with open(sys.argv[2], "w") as f:
        f.write(f"# The FRS dome knot's {what} through the physics, written by tools/knot_trajectory.py\n"
                f"# (its docstring says how). Run with --set thread.segments={segments}:\n"
                f"#   suturesim run frs-dome-knot --headless --set thread.segments={segments} \\\n"
                f"#     --script {sys.argv[2]}\n"
                "# Format: exercises/trajectory.h (positions [m], times [s], jaw [rad]: 0 closed, 0.6 open).\n"
                "keyframes:\n")
        for tr in tracks:
            tr.check_speed()
            for t, p, q, j in tr.keys:
                f.write(f"  - {{time: {t:.3f}, instrument: {tr.name}, position: [{p[0]:.5f}, {p[1]:.5f}, {p[2]:.5f}], "
                        f"orientation: {{quaternion: [{q[0]:.6f}, {q[1]:.6f}, {q[2]:.6f}, {q[3]:.6f}]}}, jaw: {j:.2f}}}\n")


if __name__ == "__main__":
    main()
