//! What one solve may be asked: the sizes of its discretisations, the ranges of its
//! dimensionless groups, the section table's and the transient's bounds. The model's own
//! checks ([`crate::profile::Profile::taper`], the bases' constructors) hold the hard bounds;
//! these are the published caps a caller (the server) enforces before it builds a study, each
//! set where the solvers' measured accuracy and cost say (the README's "Limits",
//! `bench/README.md`).

/// The model's limits in force (defaults: [`ModelLimits::default`]).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ModelLimits {
    /// Largest speed ratio `|γ|`.
    pub max_speed_ratio: f64,
    /// Most AMM modes.
    pub max_modes: usize,
    /// Most FEM elements (20,000 DOFs: the banded solver's measured error there is ~1e-12,
    /// the cost ~20 ms per speed).
    pub max_elements: usize,
    /// Most PIM nodes (20,000 DOFs, as FEM).
    pub max_nodes: usize,
    /// Most PIM support nodes (past 8 the degree-`2n_s - 1` interpolants are under-integrated
    /// and ill-conditioned: measured errors grow to 1e-4).
    pub max_support_nodes: usize,
    /// Most PIM Gauss points per cell (the least is 3: with 2 the PIM mass is nearly singular
    /// and spurious divergent modes appear).
    pub max_gauss_points: usize,
    /// Most frequencies per speed (also at most each method's DOF count).
    pub max_num_frequencies: usize,
    /// Most mode-shape stations.
    pub max_mode_shape_stations: usize,
    /// Most frequencies a converged reference gives.
    pub max_reference_frequencies: usize,
    /// Most transverse DOFs per method for the coupled models (dense solves of twice the
    /// size; gyroscopic: an SVD of four times), and bending DOFs per method for the model
    /// with twist (`docs/model.md` §14: a dense solve of four times).
    pub max_coupled_dofs: usize,
    /// Most transverse DOFs per method in a transient (a dense LU of up to twice that per
    /// step).
    pub max_transient_dofs: usize,
    /// Most samples per transient history.
    pub max_samples: usize,
    /// Smallest transient integration step, seconds.
    pub min_step: f64,
    /// Most integration steps per transient history.
    pub max_steps: usize,
    /// Longest simulated time and ramp time, seconds.
    pub max_duration: f64,
    /// Largest transient final speed, rad/s.
    pub max_final_speed: f64,
    /// Smallest stiffness-to-mass ratio `ν` (given, or from the materials).
    pub min_nu: f64,
    /// Largest stiffness-to-mass ratio `ν`.
    pub max_nu: f64,
    /// Largest hub ratio `δ = R/L`.
    pub max_hub_ratio: f64,
    /// Largest tip mass ratio `μ = m_tip/(ρ̄bhL)`.
    pub max_tip_mass_ratio: f64,
    /// Largest gradient index `N` (past 1000 its ν is the all-metal one to 0.4 %).
    pub max_gradient_index: f64,
    /// Most stations in a section table.
    pub max_sections: usize,
    /// Largest ratio of a section table's largest to smallest mass, or stiffness.
    pub max_section_ratio: f64,
    /// Largest taper ratio, tip over root.
    pub max_taper_ratio: f64,
    /// Largest pitch or twist magnitude, degrees (`docs/model.md` §11).
    pub max_angle_degrees: f64,
    /// Largest precone magnitude, degrees (`docs/model.md` §11).
    pub max_precone_degrees: f64,
}

impl Default for ModelLimits {
    fn default() -> Self {
        Self {
            max_speed_ratio: 1e4,
            max_modes: 60,
            max_elements: 10_000,
            max_nodes: 10_001,
            max_support_nodes: 8,
            max_gauss_points: 20,
            max_num_frequencies: 50,
            max_mode_shape_stations: 1001,
            max_reference_frequencies: 20,
            max_coupled_dofs: 200,
            max_transient_dofs: 100,
            max_samples: 10_001,
            min_step: 1e-4,
            max_steps: 200_000,
            max_duration: 600.0,
            max_final_speed: 1000.0,
            min_nu: 1e-6,
            max_nu: 1e6,
            max_hub_ratio: 1e3,
            max_tip_mass_ratio: 1e3,
            max_gradient_index: 1e3,
            max_sections: 1000,
            max_section_ratio: crate::profile::MAX_SECTION_RATIO,
            max_taper_ratio: crate::profile::MAX_TAPER_RATIO,
            max_angle_degrees: crate::twist::MAX_ANGLE_DEGREES,
            max_precone_degrees: crate::twist::MAX_PRECONE_DEGREES,
        }
    }
}
