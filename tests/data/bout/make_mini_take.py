#!/usr/bin/env python3
"""Writes mini_take.bvh: a small synthetic boxer take made by the project (no captured data), so the
runtime's tests run on a real packed bout asset without the raw takes installed. A 21-node humanoid
(cm, Y-up, facing +Z, orthodox: left side forward) performs every action the bout requires, one move
after another, each starting and ending in guard. Deterministic: the same script writes the same
bytes (the sha256 in mini_takes.xml). Regenerate the asset with tests/data/bout/make (docs/runtime.md).
"""
import math
import sys

RATE = 30
JOINTS = [  # name, parent, offset (cm)
    ("Hips", None, (0, 0, 0)),
    ("Spine", "Hips", (0, 10, 0)),
    ("Chest", "Spine", (0, 16, 0)),
    ("Neck", "Chest", (0, 22, 0)),
    ("Head", "Neck", (0, 9, 0)),
    ("LeftShoulder", "Chest", (4, 18, 0)),
    ("LeftArm", "LeftShoulder", (13, 0, 0)),
    ("LeftForeArm", "LeftArm", (28, 0, 0)),
    ("LeftHand", "LeftForeArm", (25, 0, 0)),
    ("RightShoulder", "Chest", (-4, 18, 0)),
    ("RightArm", "RightShoulder", (-13, 0, 0)),
    ("RightForeArm", "RightArm", (-28, 0, 0)),
    ("RightHand", "RightForeArm", (-25, 0, 0)),
    ("LeftUpLeg", "Hips", (9, -5, 0)),
    ("LeftLeg", "LeftUpLeg", (0, -42, 0)),
    ("LeftFoot", "LeftLeg", (0, -40, 0)),
    ("LeftToe", "LeftFoot", (0, -6, 12)),
    ("RightUpLeg", "Hips", (-9, -5, 0)),
    ("RightLeg", "RightUpLeg", (0, -42, 0)),
    ("RightFoot", "RightLeg", (0, -40, 0)),
    ("RightToe", "RightFoot", (0, -6, 12)),
]
END_SITES = {"Head": (0, 16, 0), "LeftHand": (8, 0, 0), "RightHand": (-8, 0, 0), "LeftToe": (0, 0, 7), "RightToe": (0, 0, 7)}
STAND = 93.0  # hip height, cm

# The guard: upper arms down and forward, forearms bent up to the chin; knees a little bent.
GUARD = {
    "LeftArm": (-62, 0, -48), "LeftForeArm": (0, 0, -118), "RightArm": (62, 0, 48), "RightForeArm": (0, 0, 118),
    "LeftUpLeg": (0, -8, 0), "LeftLeg": (0, 14, 0), "RightUpLeg": (0, -8, 0), "RightLeg": (0, 14, 0),
    "Chest": (0, 4, 0), "Head": (0, -4, 0),
}


def smooth(u):
    u = min(max(u, 0.0), 1.0)
    return u * u * (3 - 2 * u)


def bump(u):
    """0 at both ends, 1 in the middle, smooth."""
    return math.sin(math.pi * min(max(u, 0.0), 1.0)) ** 2


class Pose:
    def __init__(self):
        self.root = [0.0, STAND, 0.0]
        self.yaw = 0.0
        self.rot = {name: list(GUARD.get(name, (0, 0, 0))) for name, _, _ in JOINTS}  # (Z, X, Y) degrees

    def add(self, joint, dz=0.0, dx=0.0, dy=0.0):
        r = self.rot[joint]
        r[0] += dz
        r[1] += dx
        r[2] += dy


def guard(p, u, t):
    p.root[1] += 0.8 * math.sin(2 * math.pi * t * 1.5)
    p.add("Chest", dz=1.5 * math.sin(2 * math.pi * t))


def jab(p, u, t):  # the lead (left) hand straight out
    b = bump(u)
    p.add("LeftArm", dz=55 * b, dy=-40 * b)
    p.add("LeftForeArm", dy=112 * b)
    p.add("Chest", dy=-8 * b)


def cross(p, u, t):  # the rear (right) hand, the hips turning into it
    b = bump(u)
    p.add("RightArm", dz=-55 * b, dy=38 * b)
    p.add("RightForeArm", dy=-112 * b)
    p.add("Hips", dy=-22 * b)
    p.add("Chest", dy=-10 * b)


def block(p, u, t):
    b = bump(u)
    p.add("LeftArm", dz=25 * b, dy=20 * b)
    p.add("RightArm", dz=-25 * b, dy=-20 * b)
    p.add("LeftForeArm", dy=-30 * b)
    p.add("RightForeArm", dy=30 * b)
    p.add("Chest", dx=10 * b)


def step(dxz):
    def f(p, u, t):
        s = smooth(u)
        p.root[0] += dxz[0] * s
        p.root[2] += dxz[1] * s
        p.root[1] -= 2.0 * bump(u)
        p.add("LeftUpLeg", dx=-18 * bump(2 * u))
        p.add("LeftLeg", dx=22 * bump(2 * u))
        p.add("RightUpLeg", dx=-18 * bump(2 * u - 1))
        p.add("RightLeg", dx=22 * bump(2 * u - 1))
    return f


def turn(deg):
    def f(p, u, t):
        p.yaw += deg * smooth(u)
        p.add("LeftUpLeg", dx=-12 * bump(2 * u))
        p.add("RightUpLeg", dx=-12 * bump(2 * u - 1))
    return f


def hit_reaction(p, u, t):
    b = bump(u)
    p.add("Head", dx=-25 * b)
    p.add("Chest", dx=-12 * b)
    p.root[2] -= 6 * b


def fall(p, u, t):
    s = smooth(u)
    p.root[1] -= 70 * s
    p.root[2] -= 25 * s
    p.add("Hips", dx=-70 * s)
    p.add("LeftUpLeg", dx=-60 * s)
    p.add("RightUpLeg", dx=-60 * s)
    p.add("LeftLeg", dx=40 * s)
    p.add("RightLeg", dx=40 * s)


def get_up(p, u, t):
    fall(p, 1 - u, t)
    p.root[2] += 25 * smooth(u)  # stands up where it fell


MOVES = [  # clip id, action, seconds, function, impact (joint, target, fraction of the clip)
    ("guard_01", "guard", 1.0, guard, None),
    ("jab_01", "jab", 0.5, jab, ("LeftHand", "head", 0.5)),
    ("guard_02", "guard", 0.6, guard, None),
    ("cross_01", "cross", 0.6, cross, ("RightHand", "head", 0.5)),
    ("block_01", "block", 0.6, block, None),
    ("step_forward_01", "step_forward", 0.5, step((0, 25)), None),
    ("step_back_01", "step_back", 0.5, step((0, -25)), None),
    ("step_left_01", "step_left", 0.5, step((22, 0)), None),
    ("step_right_01", "step_right", 0.5, step((-22, 0)), None),
    ("turn_left_small_01", "turn_left_small", 0.5, turn(25), None),
    ("turn_right_small_01", "turn_right_small", 0.5, turn(-25), None),
    ("turn_left_large_01", "turn_left_large", 0.7, turn(70), None),
    ("turn_right_large_01", "turn_right_large", 0.7, turn(-70), None),
    ("hit_reaction_01", "hit_reaction", 0.5, hit_reaction, None),
    ("fall_01", "fall", 1.0, fall, None),
    ("get_up_01", "get_up", 1.0, get_up, None),
]


def frames():
    """Every frame of the take, and each move's start and end time."""
    out, spans = [], []
    base_xz, base_yaw = [0.0, 0.0], 0.0
    t0 = 0.0
    n_total = 0
    for cid, action, secs, fn, impact in MOVES:
        n = int(round(secs * RATE))
        spans.append((cid, action, t0, t0 + n / RATE, impact))
        for k in range(n):
            u = k / n
            p = Pose()
            fn(p, u, (n_total + k) / RATE)
            # The move's root motion is in its start frame; chain it onto where the last one ended.
            c, s = math.cos(math.radians(base_yaw)), math.sin(math.radians(base_yaw))
            x, z = p.root[0], p.root[2]
            p.root[0] = base_xz[0] + c * x + s * z
            p.root[2] = base_xz[1] - s * x + c * z
            p.yaw += base_yaw
            out.append(p)
        # Where this move ends (its u = 1 pose) is where the next one starts.
        end = Pose()
        fn(end, 1.0, (n_total + n) / RATE)
        c, s = math.cos(math.radians(base_yaw)), math.sin(math.radians(base_yaw))
        x, z = end.root[0], end.root[2]
        end.root[0] = base_xz[0] + c * x + s * z
        end.root[2] = base_xz[1] - s * x + c * z
        end.yaw += base_yaw
        base_xz = [end.root[0], end.root[2]]
        base_yaw = end.yaw
        n_total += n
        t0 += n / RATE
    out.append(end)  # the last move's end, so that its clip covers its last frame
    return out, spans


def write_bvh(path, poses):
    children = {}
    for name, parent, _ in JOINTS:
        children.setdefault(parent, []).append(name)
    offsets = {name: off for name, _, off in JOINTS}
    lines = ["HIERARCHY"]

    def emit(name, depth):
        ind = "  " * depth
        lines.append(f"{ind}{'ROOT' if depth == 0 else 'JOINT'} {name}")
        lines.append(f"{ind}{{")
        ox, oy, oz = offsets[name]
        lines.append(f"{ind}  OFFSET {ox:.2f} {oy:.2f} {oz:.2f}")
        if depth == 0:
            lines.append(f"{ind}  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation")
        else:
            lines.append(f"{ind}  CHANNELS 3 Zrotation Xrotation Yrotation")
        for c in children.get(name, []):
            emit(c, depth + 1)
        if name in END_SITES:
            ex, ey, ez = END_SITES[name]
            lines.append(f"{ind}  End Site")
            lines.append(f"{ind}  {{")
            lines.append(f"{ind}    OFFSET {ex:.2f} {ey:.2f} {ez:.2f}")
            lines.append(f"{ind}  }}")
        lines.append(f"{ind}}}")

    emit("Hips", 0)
    lines.append("MOTION")
    lines.append(f"Frames: {len(poses)}")
    lines.append(f"Frame Time: {1.0 / RATE:.6f}")
    order = []

    def walk(name):
        order.append(name)
        for c in children.get(name, []):
            walk(c)

    walk("Hips")
    for p in poses:
        vals = [p.root[0], p.root[1], p.root[2]]
        for name in order:
            z, x, y = p.rot[name]
            if name == "Hips":
                y += p.yaw
            vals += [z, x, y]
        lines.append(" ".join(f"{v:.2f}" for v in vals))
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "mini_take.bvh"
    poses, spans = frames()
    write_bvh(out, poses)
    for cid, action, a, b, impact in spans:
        imp = f" impact {impact[0]} {impact[1]} {a + impact[2] * (b - a):.3f}" if impact else ""
        print(f"{cid} {action} {a:.3f} {b:.3f}{imp}")


if __name__ == "__main__":
    main()
