"""Feed-forward forces for a controller, one sample at a time.

A controller running at 1 kHz asks, at every tick, which force each actuator
must deliver to follow the planned motion (the paper's eq. 5): the inverse
model evaluated on one sample with Robot.evaluate_one. This loop simulates
the ticks (no real-time clock) and prints the forces every 0.5 s:

    python examples/feed_forward.py
"""

import time

import paradyn

RATE = 1000  # Hz, the control loop
DURATION = 3.0  # s, one period of eq. (5)
PRINT_EVERY = 500  # ticks: every 0.5 s


def setpoint(robot, t):
    """The planned pose and its first two derivatives at time t (s), eq. (5)."""
    motion = paradyn.cosine_motion([t], home_height=robot.home_height)
    return motion.q[0], motion.qd[0], motion.qdd[0]


def main():
    robot = paradyn.Robot()
    ticks = int(round(DURATION * RATE))
    print("     t (s)   f_A (N)   f_B (N)   f_C (N)")
    spent = 0.0
    for tick in range(ticks + 1):
        t = tick / RATE
        q, qd, qdd = setpoint(robot, t)
        start = time.perf_counter()
        forces = robot.evaluate_one(q, qd, qdd).force  # what the actuators' force loops track
        spent += time.perf_counter() - start
        if tick % PRINT_EVERY == 0:
            print(f"{t:10.3f}" + "".join(f"{f:10.3f}" for f in forces))
    print(f"{ticks + 1} ticks, {1e6 * spent / (ticks + 1):.0f} us per evaluation "
          f"(budget at {RATE} Hz: {1e6 / RATE:.0f} us)")


if __name__ == "__main__":
    main()
