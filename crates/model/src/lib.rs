//! # spinmodes-model
//!
//! Natural frequencies of a rotating cantilever on a hub (a functionally graded beam, a taper or
//! a blade's section table) by the assumed mode method, finite elements and the point
//! interpolation method, as stated in the project's `docs/model.md`. This crate is the model
//! alone: it knows no HTTP, no async runtime and no command line. The `spinmodes` server turns
//! requests into [`study::Study`] values and studies into answers; a script, a benchmark or a
//! test calls the same functions.
//!
//! ```
//! use spinmodes_model::material::{GradedMaterial, PAPER_CERAMIC, PAPER_METAL};
//! use spinmodes_model::{Bending, Discretization, Problem, SolveOptions, natural_frequencies};
//!
//! // The paper's Table 1: N = 0.5, chordwise, no hub; FEM with 10 elements.
//! let material = GradedMaterial::new(PAPER_CERAMIC, PAPER_METAL, 0.5).unwrap();
//! let problem = Problem::new(material.nu(), 0.0, 0.0, Bending::Chordwise).unwrap();
//! let options = SolveOptions { num_frequencies: 1, mode_shape_stations: 0 };
//! let rows = natural_frequencies(&Discretization::PAPER_FEM, &problem, &[1.0, 5.0], options)
//!     .unwrap();
//! let first: Vec<f64> = rows.iter().map(|r| r.modes[0].frequency().unwrap()).collect();
//! // The paper prints 4.4846 and 4.9326 (`docs/model.md` §4).
//! assert!((first[0] - 4.4846).abs() < 1e-3 && (first[1] - 4.9326).abs() < 2e-3);
//! ```
//!
//! ## The one-way order of the modules
//!
//! Data flows one way, and so do the imports. The modules are declared below in layers (one
//! group of declarations a layer); a module may use only modules of the layers declared
//! before its own, never one of its own layer or a later one (its own submodules are its
//! own). `crates/model/tests/model/layers.rs` reads every file and fails on an arrow that
//! breaks the order.
//!
//! 1. Foundations: [`error`] (the one error type; why a metered solve stopped),
//!    [`quadrature`] (Gauss rules), [`mac`] (mode vectors and the modal assurance criterion).
//! 2. [`work`] (the work meter), [`polynomials`] (ElastoDyn mode-shape fits), [`material`]
//!    (grading, section integrals, `ν`), [`profile`] (the section along the span, its tension
//!    integrals).
//! 3. [`problem`] (the dimensionless groups and the centrifugal tension), [`twist`] (the
//!    twisted section: principal stiffnesses and angle, §11).
//! 4. [`basis`] (what a method is: AMM, FEM, PIM, the axial bases, the profiled and the
//!    flap–lag decorators), [`units`] (the time scale `T`, physical units), [`shooting`] (the
//!    strong form solved independently, for checks), [`limits`] (what one solve may be asked).
//! 5. [`assemble`] (the matrices from any basis).
//! 6. [`solve`] (dense, banded and factored paths; the batched small-problem eigen-solver).
//! 7. [`cache`] (prepared solvers kept between studies), [`mod@reference`] (a converged
//!    reference), [`coupled`] (the coupled axial–bending and gyroscopic models), [`torsion`] (bending,
//!    torsion and stretching with section offsets: BModes' model, §14).
//! 8. [`study`] (many methods at many speeds; Campbell crossings and mode tracking).
//! 9. [`transient`] (the spin-up transient).

// The layers, foundations first; each may use only the layers above it.
pub mod error;
pub mod mac;
pub mod quadrature;

// Counting, fitting and the data of the beam.
pub mod material;
pub mod polynomials;
pub mod profile;
pub mod work;

// The problem and the twisted section.
pub mod problem;
pub mod thick;
pub mod twist;

// Units, the independent strong-form oracle, the bases, and what a solve may be asked.
pub mod basis;
pub mod limits;
pub mod shooting;
pub mod units;

// Assembly.
pub mod assemble;

// The eigen-solvers.
pub mod solve;

// What the solvers feed: the cache, the reference, the coupled models.
pub mod cache;
pub mod coupled;
pub mod reference;
pub mod torsion;

// Studies.
pub mod study;

// The spin-up transient (a study of its own kind).
pub mod transient;

pub use basis::Discretization;
pub use error::ModelError;
pub use problem::{Bending, Problem};
pub use solve::{ModalSystem, Mode, SolveOptions, Solver, SpeedSolution, natural_frequencies};
