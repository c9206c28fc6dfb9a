"""An independent reference for the free-fall study: the run's arm as a chain of rigid uniform
rods, from Lagrange's equations written here (not flexarm's), integrated by SciPy.

The chain's parameters come from the run's scenario through flexarm itself (Model.from_scenario
and the scenario's initial state), so the reference sees the arm exactly as the run did; only
the dynamics are independent.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional, Tuple

import numpy as np

from ..results import Run


@dataclass
class RigidChain:
    """A chain of uniform rigid rods in the plane: lengths (m), masses per length (kg/m), hub
    inertias (kg m², each turning with its own link), a point payload at the last tip (kg,
    kg m²), gravity (m/s²) along −y, and loads fixed to each link's tip (kg, kg m², the inertia
    turning with that link: a motor's stator at the next joint)."""

    lengths: np.ndarray
    mass_per_length: np.ndarray
    hub_inertia: np.ndarray
    payload_mass: float = 0.0
    payload_inertia: float = 0.0
    gravity: float = 0.0
    tip_mass: np.ndarray = field(default_factory=lambda: np.zeros(0))
    tip_inertia: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self):
        n = len(self.lengths)
        self.lengths = np.asarray(self.lengths, dtype=float)
        self.mass_per_length = np.asarray(self.mass_per_length, dtype=float)
        self.hub_inertia = np.asarray(self.hub_inertia, dtype=float)
        self.tip_mass = np.asarray(self.tip_mass, dtype=float) if len(self.tip_mass) \
            else np.zeros(n)
        self.tip_inertia = np.asarray(self.tip_inertia, dtype=float) if len(self.tip_inertia) \
            else np.zeros(n)

    @staticmethod
    def from_model(model) -> "RigidChain":
        """The chain of a flexarm.Model: its links' lengths, masses, hub inertias and tip loads,
        its payload and gravity (the links' flexibility left out)."""
        links = model.links
        return RigidChain(np.array([link.length for link in links]),
                          np.array([link.mass_per_length for link in links]),
                          np.array([link.hub_inertia for link in links]),
                          float(model.payload_mass), float(model.payload_inertia),
                          float(model.gravity),
                          np.array([link.tip_mass for link in links]),
                          np.array([link.tip_inertia for link in links]))

    def _terms(self):
        """A (N x N) with M(phi)_ik = A_ik cos(phi_i - phi_k) + diag(extra), and the gravity
        moments b_i (dV/dphi_i = g b_i cos phi_i), for absolute link angles phi."""
        L, m = self.lengths, self.mass_per_length * self.lengths
        n = len(L)
        # Bodies: the n rods (at their middles), then the n tip loads (the payload on the last).
        # arms[j, i]: the lever of link i's rate in body j's velocity.
        arms = np.zeros((2 * n, n))
        for j in range(n):
            arms[j, :j] = L[:j]
            arms[j, j] = L[j] / 2
            arms[n + j, :j + 1] = L[:j + 1]
        tip_loads = self.tip_mass.copy()
        tip_loads[-1] += self.payload_mass
        masses = np.concatenate([m, tip_loads])
        A = np.einsum("j,ji,jk->ik", masses, arms, arms)
        extra = m * L ** 2 / 12 + self.hub_inertia + self.tip_inertia
        extra[-1] += self.payload_inertia
        return A, extra, masses @ arms

    def accelerations(self, phi: np.ndarray, rate: np.ndarray) -> np.ndarray:
        """Lagrange's equations of the chain: M(phi) phi'' = -C(phi) rate² - g b cos phi, with
        C_ik = A_ik sin(phi_i - phi_k)."""
        A, extra, b = self._terms()
        difference = phi[:, None] - phi[None, :]
        M = A * np.cos(difference) + np.diag(extra)
        force = -(A * np.sin(difference)) @ (rate ** 2) - self.gravity * b * np.cos(phi)
        return np.linalg.solve(M, force)

    def energy(self, phi: np.ndarray, rate: np.ndarray) -> float:
        """Kinetic plus gravity energy (J, gravity's datum at the base) at absolute angles phi."""
        A, extra, b = self._terms()
        M = A * np.cos(phi[:, None] - phi[None, :]) + np.diag(extra)
        return float(0.5 * rate @ M @ rate + self.gravity * b @ np.sin(phi))

    def simulate(self, theta0, dtheta0, t: np.ndarray, rtol: float = 1e-12,
                 atol: float = 1e-12) -> Tuple[np.ndarray, np.ndarray]:
        """Hub angles and rates (rows, N) at times t from the state theta0, dtheta0, in flexarm's
        convention (theta_1 from the x axis, theta_i relative to link i-1), by SciPy's solve_ivp
        (DOP853) on the absolute angles."""
        from scipy.integrate import solve_ivp

        n = len(self.lengths)
        phi0, rate0 = np.cumsum(theta0), np.cumsum(dtheta0)

        def rhs(_, state):
            return np.concatenate([state[n:], self.accelerations(state[:n], state[n:])])

        solution = solve_ivp(rhs, (float(t[0]), float(t[-1])), np.concatenate([phi0, rate0]),
                             t_eval=t, method="DOP853", rtol=rtol, atol=atol)
        if not solution.success:
            raise RuntimeError(f"rigid reference: solve_ivp failed: {solution.message}")
        phi, rate = solution.y[:n].T, solution.y[n:].T
        return np.diff(phi, axis=1, prepend=0.0), np.diff(rate, axis=1, prepend=0.0)


def rigid_reference(run: Run) -> Optional[Tuple[np.ndarray, np.ndarray, RigidChain]]:
    """The run's arm as rigid uniform rods, released from the run's initial hub angles and rates,
    at the run's output times: (t, theta (rows, N), chain); None without the scenario (or one
    flexarm cannot read), a time column, or SciPy."""
    from .. import InputError, Model, load_scenario

    path = run.scenario_path()
    t = run.column("t")
    if path is None or t is None:
        return None
    try:
        model = Model.from_scenario(path)
        q0, v0 = load_scenario(path).initial_state()
    except InputError:  # unreadable or invalid (a missing file too)
        return None
    chain = RigidChain.from_model(model)
    if len(chain.lengths) == 0 or len(chain.lengths) != run.link_count:
        return None
    joints = list(model.joint_indices)
    try:
        theta, _ = chain.simulate(np.asarray(q0)[joints], np.asarray(v0)[joints], t)
    except (ImportError, RuntimeError):
        return None
    return t, theta, chain
