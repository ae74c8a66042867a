//! The library's one error type: every impossible input at the library boundary is a
//! [`ModelError`] naming the offending quantity and the reason, never a panic.

use thiserror::Error;

/// An input the model cannot accept, or a numerical breakdown it detected.
///
/// `field` names the quantity in the vocabulary of `docs/model.md` (for example `gradient_index`,
/// `support_nodes`); the HTTP layer maps it onto the request's JSON pointer.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    /// A parameter is outside its admissible range.
    #[error("{field}: {reason}")]
    InvalidParameter {
        /// The parameter's name.
        field: &'static str,
        /// Why the value is not admissible.
        reason: String,
    },
    /// The (tip-mass augmented) mass matrix is not positive definite, so the generalised
    /// eigenproblem of `docs/model.md` section 2 cannot be reduced by Cholesky.
    #[error("mass matrix is not positive definite: {0}")]
    MassNotPositiveDefinite(String),
    /// The eigen-solver failed to converge.
    #[error("eigen-solver did not converge: {0}")]
    EigenSolverFailed(String),
    /// The work was stopped by its [`crate::work::Meter`].
    #[error("{}", match .0 {
        StopReason::Cancelled => "the work was cancelled",
        StopReason::Deadline => "the work passed its time limit",
        StopReason::Budget => "the work needed more than its estimate",
    })]
    Stopped(StopReason),
}

/// Why a metered study stopped ([`crate::work::Meter`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// The caller cancelled it (its client went away or its time ran out).
    Cancelled,
    /// Its deadline passed.
    Deadline,
    /// It needed more work than its budget (its estimate).
    Budget,
}

impl ModelError {
    /// Shorthand for [`ModelError::InvalidParameter`].
    pub fn invalid(field: &'static str, reason: impl Into<String>) -> Self {
        Self::InvalidParameter {
            field,
            reason: reason.into(),
        }
    }
}

/// Checks that `value` is finite and strictly positive (`docs/model.md` section 1 sizes and moduli).
pub(crate) fn require_positive(field: &'static str, value: f64) -> Result<(), ModelError> {
    if !value.is_finite() {
        return Err(ModelError::invalid(
            field,
            format!("must be finite, got {value}"),
        ));
    }
    if value <= 0.0 {
        return Err(ModelError::invalid(
            field,
            format!("must be positive, got {value}"),
        ));
    }
    Ok(())
}

/// Checks that `value` is finite and not negative (hub ratio, tip mass, gradient index).
pub(crate) fn require_non_negative(field: &'static str, value: f64) -> Result<(), ModelError> {
    if !value.is_finite() {
        return Err(ModelError::invalid(
            field,
            format!("must be finite, got {value}"),
        ));
    }
    if value < 0.0 {
        return Err(ModelError::invalid(
            field,
            format!("must not be negative, got {value}"),
        ));
    }
    Ok(())
}
