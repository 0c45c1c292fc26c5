"""A rehearsal of identification in MuJoCo: the robot as built, simulated on
its exported model, measured as a test bench would (docs/identification.md).

:func:`measured_run` drives a robot's MuJoCo model (``paradyn
export-mjcf``: friction as the actuated joints' damping and dry friction)
along a motion with a stroke PD controller at MuJoCo's time step plus the
feed-forward forces of another robot (the config, as the machine's
controller knows it), and samples the strokes and the forces it applies at
a given rate, with Gaussian noise. Nothing of paradyn's dynamics enters the
measurements but the feed-forward: they are MuJoCo's.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParadynError


def measured_run(real, motion, *, controller=None, rate=1000.0, stroke_noise=1e-6, force_noise=5.0,
                 stiffness=None, damping=None, seed=0):
    """Strokes and forces of `real` in MuJoCo following `motion`.

    Parameters
    ----------
    real : paradyn.Robot
        The robot as built: its exported model is simulated.
    motion : paradyn.Motion
        Starting at rest at home (as :func:`paradyn.identify.excitation`'s do).
    controller : paradyn.Robot, optional
        Whose inverse dynamics is the feed-forward; default `real`.
    rate : float
        Samples per second (Hz); MuJoCo's time step must divide its period.
    stroke_noise, force_noise : float
        Standard deviations of the noise added to the strokes (m) and forces (N).
    stiffness, damping : float, optional
        The PD gains (N/m, N s/m); default 4e4 and 400 per kg of the
        robot's heaviest body.
    seed : int
        Of the noise.

    Returns
    -------
    t : ndarray, shape (N,)
    strokes, forces : ndarray, shape (N, n)

    Raises
    ------
    ParadynError
        When the motion does not start at home, or MuJoCo loses the motion
        (a stroke 1 % of the robot's size off).
    """
    import mujoco
    from scipy.interpolate import CubicSpline

    from ..export.mjcf import mjcf

    controller = real if controller is None else controller
    k = len(real.coordinates)
    if np.abs(motion.q[0] - real.home).max() > 1e-12 or np.abs(motion.qd[0]).max() > 1e-12:
        raise ParadynError("the motion must start at rest at home, where MuJoCo's model starts")
    model = mujoco.MjModel.from_xml_string(mjcf(real))
    data = mujoco.MjData(model)
    step = model.opt.timestep
    per_sample = round(1.0 / (rate * step))
    if per_sample < 1 or abs(per_sample * step * rate - 1.0) > 1e-9:
        raise ParadynError(f"rate: {rate:g} Hz is not a whole number of MuJoCo's steps of {step:g} s")
    home = real.evaluate_one(real.home, np.zeros(k), np.zeros(k))["stroke"]
    joints = []
    for i in range(len(real.legs)):
        leg = real.model.leg(i)
        joint = model.joint(f"{leg.name}_{leg.bodies[leg.actuated][0]}")
        joints.append((joint.qposadr[0], joint.dofadr[0]))
    position_at, velocity_at = (np.array(index) for index in zip(*joints))
    reference = controller.run(motion, outputs=("stroke", "stroke_rate", "force"))
    stroke, stroke_rate, feed = (CubicSpline(motion.t, reference[name]) for name in ("stroke", "stroke_rate", "force"))
    heaviest = max(float(np.max(real.inertial_parameters.values[[
        i for i, name in enumerate(real.inertial_parameters.names) if name.endswith(".m")]])), 1.0)
    kp = 4e4 * heaviest if stiffness is None else stiffness
    kd = 400.0 * heaviest if damping is None else damping
    t = np.arange(0.0, motion.t[-1] + 0.5 / rate, 1.0 / rate)
    t = t[t <= motion.t[-1]]
    strokes, forces = np.empty((len(t), len(joints))), np.empty((len(t), len(joints)))
    for n, start in enumerate(t):
        for m in range(per_sample):
            now = start + m * step
            position = data.qpos[position_at] + home
            control = feed(now) + kp * (stroke(now) - position) + kd * (stroke_rate(now) - data.qvel[velocity_at])
            if m == 0:
                strokes[n], forces[n] = position, control
            data.ctrl[:] = control
            mujoco.mj_step(model, data)
    lost = np.abs(strokes - stroke(t)).max()
    if not lost < 0.01 * real.model.characteristic_length:
        raise ParadynError(f"MuJoCo lost the motion: a stroke {lost:.3g} m off (raise the gains, slow the motion)")
    rng = np.random.default_rng(seed)
    return (t, strokes + rng.normal(0.0, stroke_noise, strokes.shape),
            forces + rng.normal(0.0, force_noise, forces.shape))
