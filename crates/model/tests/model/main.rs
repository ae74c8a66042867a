//! The library's tests, in one crate (one link of the library instead of one per file): each
//! module holds the model to published values, identities or an independent oracle.

mod common;
mod coupled;
mod discretisations;
mod fine_meshes;
mod layers;
mod material;
mod non_uniform;
mod pinned;
mod properties;
mod published_values;
mod thick;
mod torsion;
mod transient;
mod twisted;
