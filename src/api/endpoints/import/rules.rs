//! `POST /v1/import/elastodyn` and `POST /v1/import/bmodes`: blade files' texts in a JSON
//! body (issue 26). The files are read by [`crate::import`]; what is checked here is the
//! body's shape, and the radii when given.

use serde::Deserialize;

use crate::api::error::ApiError;
use crate::api::inputs::Given;
use crate::import::{ImportError, Imported};
use crate::objects_only;

/// The body of `/v1/import/elastodyn`.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct ElastoDynImport {
    /// The ElastoDyn blade file's text (required).
    pub blade_file: Given<String>,
    /// The main ElastoDyn file's text: rotor speed, precone, pitch, radii and tip mass.
    pub main_file: Given<String>,
    /// `TipRad` (m): required without a main file; given, it overrides the main file's.
    pub tip_radius: Given<f64>,
    /// `HubRad` (m): likewise.
    pub hub_radius: Given<f64>,
}

/// The body of `/v1/import/elastodyn-tower`.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct ElastoDynTowerImport {
    /// The ElastoDyn tower file's text (required).
    pub tower_file: Given<String>,
    /// The main ElastoDyn file's text (required): the tower's height and the RNA.
    pub main_file: Given<String>,
    /// The blade file's text (required): the blades' mass in the RNA.
    pub blade_file: Given<String>,
}

/// The body of `/v1/import/bmodes`.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(remote = "Self", deny_unknown_fields, default)]
pub struct BModesImport {
    /// The `.bmi` main file's text (required).
    pub main_file: Given<String>,
    /// The section-properties file's text (required).
    pub section_properties_file: Given<String>,
}

objects_only!(ElastoDynImport, ElastoDynTowerImport, BModesImport);

impl crate::api::json_body::EndpointFields for ElastoDynImport {}
impl crate::api::json_body::EndpointFields for BModesImport {}
impl crate::api::json_body::EndpointFields for ElastoDynTowerImport {}

fn required<'a>(field: &str, value: &'a Option<String>) -> Result<&'a str, ApiError> {
    value
        .as_deref()
        .ok_or_else(|| ApiError::invalid(format!("/{field}"), "is required (the file's text)"))
}

/// A file error as a 422 at the file's field, its line and what was expected in the detail.
pub fn file_error(error: ImportError) -> ApiError {
    let detail = if error.line > 0 {
        format!("line {}: {}", error.line, error.message)
    } else {
        error.message.clone()
    };
    ApiError::invalid(format!("/{}", error.file), detail)
}

impl ElastoDynImport {
    /// Reads the files.
    pub fn import(&self) -> Result<Imported, ApiError> {
        for (field, value) in [
            ("tip_radius", *self.tip_radius),
            ("hub_radius", *self.hub_radius),
        ] {
            if let Some(v) = value {
                crate::api::inputs::non_negative(&format!("/{field}"), v)?;
            }
        }
        crate::import::elastodyn::import(crate::import::elastodyn::ElastoDynFiles {
            blade_file: required("blade_file", &self.blade_file)?,
            main_file: self.main_file.as_deref(),
            tip_radius: *self.tip_radius,
            hub_radius: *self.hub_radius,
        })
        .map_err(file_error)
    }
}

impl ElastoDynTowerImport {
    /// Reads the files.
    pub fn import(&self) -> Result<Imported, ApiError> {
        crate::import::elastodyn_tower::import(crate::import::elastodyn_tower::TowerFiles {
            tower_file: required("tower_file", &self.tower_file)?,
            main_file: required("main_file", &self.main_file)?,
            blade_file: required("blade_file", &self.blade_file)?,
        })
        .map_err(file_error)
    }
}

impl BModesImport {
    /// Reads the files.
    pub fn import(&self) -> Result<Imported, ApiError> {
        crate::import::bmodes::import(crate::import::bmodes::BModesFiles {
            main_file: required("main_file", &self.main_file)?,
            section_properties_file: required(
                "section_properties_file",
                &self.section_properties_file,
            )?,
        })
        .map_err(file_error)
    }
}
