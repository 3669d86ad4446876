use alloc::string::String;
use core::fmt;

/// The crate's one error type. Each message says what to change.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A configuration field or argument has a value that is not allowed.
    /// `field` names it, `message` says what is allowed.
    InvalidParameter {
        /// The field or argument.
        field: &'static str,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// The data cannot be used as given (empty, wrong row length, non-finite).
    InvalidData(String),
    /// A covariance matrix stayed non-positive-definite after regularisation.
    IllDefinedCovariance {
        /// The index of the offending mixture component.
        component: usize,
    },
}

impl Error {
    /// Shorthand for [`Error::InvalidParameter`].
    pub fn param(field: &'static str, message: impl Into<String>) -> Self {
        Error::InvalidParameter {
            field,
            message: message.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter { field, message } => write!(f, "invalid `{field}`: {message}"),
            Error::InvalidData(m) => write!(f, "invalid data: {m}"),
            Error::IllDefinedCovariance { component } => write!(
                f,
                "component {component} has an ill-defined empirical covariance (not positive definite after regularisation): decrease the number of components, increase reg_covar, or scale the input data"
            ),
        }
    }
}

impl core::error::Error for Error {}

/// The entry of `all` whose name (the same index of `names`) is `name`, else
/// `InvalidParameter` naming `field` and listing the names to use.
pub(crate) fn by_name<T: Copy>(
    field: &'static str,
    names: &[&str],
    all: &[T],
    name: &str,
) -> Result<T, Error> {
    names
        .iter()
        .position(|&n| n == name)
        .map(|i| all[i])
        .ok_or_else(|| {
            Error::param(
                field,
                alloc::format!("unknown value `{name}`: use {}", names.join(", ")),
            )
        })
}

/// Checks a box of `(low, high)` pairs named `field`: non-empty, one pair per
/// dimension when `dim` is given, every pair finite with low < high.
pub(crate) fn check_bounds(
    field: &'static str,
    bounds: &[(f64, f64)],
    dim: Option<usize>,
) -> Result<(), Error> {
    if let Some(d) = dim.filter(|&d| d != bounds.len()) {
        return Err(Error::param(
            field,
            alloc::format!(
                "has {} pairs for {d} dimensions: give one (low, high) per dimension",
                bounds.len()
            ),
        ));
    }
    if bounds.is_empty() {
        return Err(Error::param(
            field,
            "is empty: give one (low, high) pair per dimension",
        ));
    }
    for (i, &(lo, hi)) in bounds.iter().enumerate() {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(Error::param(
                field,
                alloc::format!("dimension {i} has ({lo}, {hi}): need finite low < high"),
            ));
        }
    }
    Ok(())
}
