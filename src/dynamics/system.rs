//! The towed planing hull as an ODE system in the state `(z_G, θ, ż_G, θ̇)` (MODEL.md, "Totals,
//! friction and the equations of motion"):
//!
//! ```text
//! M z̈_G  = W − cosθ (F_h + F_cfd) − F_b + D sinθ
//! I_yy θ̈ = M_h + M_cfd + M_b − D x_D
//! ```
//!
//! with the accelerations inside F_h, M_h moved into the 2×2 added-mass matrix. Forward speed is
//! constant, `x_G = U0 t`.

use super::friction::friction_drag_n;
use super::mass_matrix::MassMatrix;
use crate::hull::{HullLines, PrismaticHull};
use crate::integrate::OdeSystem;
use crate::model::{BuoyancyDirection, ModelOptions};
use crate::strip::{
    ForceIntegrals, GaussPieces, Needed, Quadrature, QuadratureChoice, Snapshot, TransomCorrection,
    integrate,
};
use crate::water::Water;
use crate::waves::{Wave, ramp};

/// Index of each state component.
pub const DEPTH: usize = 0;
pub const PITCH: usize = 1;
pub const DEPTH_RATE: usize = 2;
pub const PITCH_RATE: usize = 3;

/// `(z_G [m, down], θ [rad, bow up], ż_G [m/s], θ̇ [rad/s])`.
pub type State = [f64; 4];

/// Everything one evaluation of the equations of motion yields.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Evaluation {
    /// z̈_G (m/s², down) and θ̈ (rad/s², bow up).
    pub z_ddot_m_s2: f64,
    pub theta_ddot_rad_s2: f64,
    /// The integrals C_A … C_R and the cross-flow and buoyancy totals.
    pub integrals: ForceIntegrals,
    /// Hydrodynamic force `F_h = ∫ C_tr f_h` including the acceleration terms (N, up normal to
    /// the keel) and its moment M_h (N m, bow up).
    pub f_h_n: f64,
    pub m_h_n_m: f64,
    /// Friction drag D (N, aft along the keel).
    pub friction_n: f64,
    /// Tow force `R_T = (F_h + F_cfd) sinθ + D cosθ` (N), `+ F_b sinθ` with the buoyancy
    /// normal to the keel.
    pub resistance_n: f64,
    /// The vertical part of the buoyancy (N, up): F_b, or `F_b cosθ` with
    /// `buoyancy_direction = "normal"`.
    pub f_b_vertical_n: f64,
    /// Right-hand sides of the 2×2 system, R_z (N) and R_θ (N m).
    pub r_z_n: f64,
    pub r_theta_n_m: f64,
    /// The 2×2 added-mass matrix.
    pub mass_matrix: MassMatrix,
}

/// The model of one run: hull, water, speed, sea, options and quadrature.
#[derive(Clone, Debug)]
pub struct PlaningModel {
    pub hull: PrismaticHull,
    /// The hull's lines: the prism (the seed's), Fridsma's bow or an offsets table. The
    /// quadrature was built for them ([`Self::of_hull`]).
    pub lines: HullLines,
    pub water: Water,
    /// Forward speed U0 (m/s).
    pub speed_m_s: f64,
    pub wave: Wave,
    pub options: ModelOptions,
    pub quadrature: Quadrature,
    /// Duration of the wave-amplitude ramp T_r (s); 0 for none.
    pub ramp_s: f64,
    /// The friction lever x_D of `hull` with `lines` ([`HullLines::friction_lever_m`]),
    /// formed with the quadrature: a `tan` every evaluation otherwise.
    friction_lever_m: f64,
}

impl PlaningModel {
    /// A model with the seed's uniform strips of `sections` stations.
    pub fn new(
        hull: PrismaticHull,
        water: Water,
        speed_m_s: f64,
        wave: Wave,
        options: ModelOptions,
        sections: usize,
        ramp_s: f64,
    ) -> Self {
        Self::of_hull(
            hull,
            HullLines::Prism,
            water,
            speed_m_s,
            wave,
            options,
            QuadratureChoice::Uniform { sections },
            ramp_s,
        )
    }

    /// A model of the hull with `lines` (MODEL.md, "Hull geometry from an offsets table"): every
    /// station takes its own section; Gauss pieces also break at the lines' stations. With
    /// [`HullLines::Prism`] the prism with the quadrature `choice`: the seed's uniform strips or
    /// the piecewise Gauss–Legendre rule that locates keel entry and chine wetting
    /// ([`GaussPieces`]), whose crossing scan is set for `wave`. `hull.beam_m` is the transom
    /// section's beam, which Garme's transom factor uses.
    #[allow(clippy::too_many_arguments)]
    pub fn of_hull(
        hull: PrismaticHull,
        lines: HullLines,
        water: Water,
        speed_m_s: f64,
        wave: Wave,
        options: ModelOptions,
        choice: QuadratureChoice,
        ramp_s: f64,
    ) -> Self {
        let transom = TransomCorrection::new(
            options.transom_correction,
            hull.transom_x_m(),
            hull.beam_m,
            speed_m_s,
            water.gravity_m_s2,
        );
        let quadrature = Quadrature::build_for(
            choice,
            &hull,
            &lines,
            &transom,
            scan_intervals(&hull, &wave),
        );
        let friction_lever_m = lines.friction_lever_m(&hull);
        Self {
            hull,
            lines,
            water,
            speed_m_s,
            wave,
            options,
            quadrature,
            ramp_s,
            friction_lever_m,
        }
    }

    /// Weight W = M g (N).
    pub fn weight_n(&self) -> f64 {
        self.hull.mass_kg * self.water.gravity_m_s2
    }

    /// The per-instant context the sections share.
    pub fn snapshot(&self, t_s: f64, y: &State) -> Snapshot<'_> {
        let (sin_theta, cos_theta) = y[PITCH].sin_cos();
        Snapshot {
            t_s,
            x_g_m: self.speed_m_s * t_s,
            z_g_m: y[DEPTH],
            sin_theta,
            cos_theta,
            z_g_dot_m_s: y[DEPTH_RATE],
            theta_dot_rad_s: y[PITCH_RATE],
            speed_m_s: self.speed_m_s,
            vcg_m: self.hull.vcg_m,
            density_kg_m3: self.water.density_kg_m3,
            gravity_m_s2: self.water.gravity_m_s2,
            wave: &self.wave,
            ramp: ramp(t_s, self.ramp_s),
            options: &self.options,
        }
    }

    /// Evaluate the equations of motion at `(t, y)`.
    pub fn evaluate(&self, t_s: f64, y: &State) -> Evaluation {
        self.evaluate_with(t_s, y, Needed::All)
    }

    /// The accelerations `(z̈_G, θ̈)` at `(t, y)`, bit for bit those of [`Self::evaluate`],
    /// without the integrals only the diagnostics use (see [`Needed::Motion`]): what an
    /// integrator's stages need, at about three quarters of the cost.
    pub fn accelerations(&self, t_s: f64, y: &State) -> [f64; 2] {
        let e = self.evaluate_motion(t_s, y);
        [e.z_ddot_m_s2, e.theta_ddot_rad_s2]
    }

    /// The right-hand sides `(R_z, R_θ)` of the 2×2 system at `(t, y)` (N, N m), bit for bit
    /// those of [`Self::evaluate`], from the integrals the motion needs ([`Needed::Motion`]):
    /// what the calm root finds balance, at the cost of [`Self::accelerations`].
    pub fn residuals(&self, t_s: f64, y: &State) -> [f64; 2] {
        let e = self.evaluate_motion(t_s, y);
        [e.r_z_n, e.r_theta_n_m]
    }

    /// [`Self::evaluate`] from the integrals the motion needs ([`Needed::Motion`]): the
    /// accelerations, forces, friction, resistance, wetted area and length bit for bit, and
    /// the coefficients only diagnostics use (C_B, C_C, C_E … C_H, C_K, C_M, C_O … C_R) NaN.
    /// What a march shows its observer.
    pub fn evaluate_motion(&self, t_s: f64, y: &State) -> Evaluation {
        self.evaluate_with(t_s, y, Needed::Motion)
    }

    /// The equations of motion at `(t, y)` from the integrals `needed`.
    #[inline]
    fn evaluate_with(&self, t_s: f64, y: &State, needed: Needed) -> Evaluation {
        let inst = self.snapshot(t_s, y);
        let ig = integrate(&inst, &self.hull, &self.lines, &self.quadrature, needed);
        self.solve(&inst, ig)
    }

    /// Friction, the totals and the 2×2 added-mass system from the integrals `ig` at `inst`.
    fn solve(&self, inst: &Snapshot, ig: ForceIntegrals) -> Evaluation {
        let (st, ct) = (inst.sin_theta, inst.cos_theta);
        let friction_n = if self.options.friction {
            friction_drag_n(
                self.water.density_kg_m3,
                self.water.kinematic_viscosity_m2_s,
                self.speed_m_s,
                ig.wetted_area_m2,
                ig.wetted_keel_m,
                self.options.roughness_allowance,
            )
        } else {
            0.0
        };
        // The buoyancy's vertical part and its part in the tow force (MODEL.md, "Direction of
        // the buoyancy force"): all of F_b vertical (the seed), or F_b along the keel normal.
        let (f_b_vertical_n, f_b_resistance_n) = match self.options.buoyancy_direction {
            BuoyancyDirection::Vertical => (ig.f_b_n, 0.0),
            BuoyancyDirection::Normal => (ig.f_b_n * ct, ig.f_b_n * st),
        };
        let r_z = self.weight_n() - ct * (ig.f_h_no_accel_n + ig.f_cfd_n) - f_b_vertical_n
            + friction_n * st;
        let r_theta =
            ig.m_h_no_accel_n_m + ig.m_cfd_n_m + ig.m_b_n_m - friction_n * self.friction_lever_m;
        let mm = MassMatrix::new(
            self.hull.mass_kg,
            self.hull.pitch_inertia_kg_m2(),
            ig.c_a,
            ig.c_d,
            ig.c_n,
            ct,
        );
        let [z_ddot, theta_ddot] = mm.solve([r_z, r_theta]);
        // F_h and M_h with the acceleration terms m_a (z̈ cosθ − θ̈ x') restored.
        let f_h = ig.f_h_no_accel_n + z_ddot * ct * ig.c_a - theta_ddot * ig.c_d;
        let m_h = ig.m_h_no_accel_n_m + z_ddot * ct * ig.c_d - theta_ddot * ig.c_n;
        Evaluation {
            z_ddot_m_s2: z_ddot,
            theta_ddot_rad_s2: theta_ddot,
            integrals: ig,
            f_h_n: f_h,
            m_h_n_m: m_h,
            friction_n,
            resistance_n: (f_h + ig.f_cfd_n) * st + friction_n * ct + f_b_resistance_n,
            f_b_vertical_n,
            r_z_n: r_z,
            r_theta_n_m: r_theta,
            mass_matrix: mm,
        }
    }

    /// The state derivative `(ż, θ̇, z̈, θ̈)`.
    #[inline]
    pub fn derivative(&self, t_s: f64, y: &State) -> State {
        let [z_ddot, theta_ddot] = self.accelerations(t_s, y);
        [y[DEPTH_RATE], y[PITCH_RATE], z_ddot, theta_ddot]
    }

    /// The same model in another sea (the quadrature and its C_tr are kept; a Gauss rule's
    /// crossing scan follows the new wave).
    pub fn with_wave(&self, wave: Wave) -> Self {
        let scan = scan_intervals(&self.hull, &wave);
        Self {
            wave,
            quadrature: self.quadrature.with_scan_intervals(scan),
            ..self.clone()
        }
    }

    /// Vertical acceleration (m/s², down) of body station x' from z̈ and θ̈:
    /// `a_s ≈ z̈_G − x'_s θ̈ cosθ` (MODEL.md).
    pub fn station_acceleration_m_s2(x_m: f64, theta_rad: f64, e: &Evaluation) -> f64 {
        e.z_ddot_m_s2 - x_m * e.theta_ddot_rad_s2 * theta_rad.cos()
    }

    /// The reported accelerations: upward, in g (`gravity_m_s2`), at G (`−z̈_G/g`) and at the
    /// body station `bow_x_m` (Fridsma's bow gauge, [`PrismaticHull::bow_gauge_x_m`]), from the
    /// evaluation `e` at trim `theta_rad` (docs/conventions.md, "Outputs").
    pub fn upward_accelerations_g(
        bow_x_m: f64,
        gravity_m_s2: f64,
        theta_rad: f64,
        e: &Evaluation,
    ) -> (f64, f64) {
        (
            -e.z_ddot_m_s2 / gravity_m_s2,
            -Self::station_acceleration_m_s2(bow_x_m, theta_rad, e) / gravity_m_s2,
        )
    }
}

/// Crossing-scan intervals of a Gauss rule for `hull` in `wave`.
fn scan_intervals(hull: &PrismaticHull, wave: &Wave) -> usize {
    GaussPieces::scan_intervals_for(hull.length_m, wave.shortest_wavelength_m())
}

impl OdeSystem<4> for PlaningModel {
    #[inline]
    fn rhs(&mut self, t: f64, y: &State) -> State {
        self.derivative(t, y)
    }
}
