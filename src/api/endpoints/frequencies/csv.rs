//! The CSV form of a frequency table (`/v1/frequencies`, and the tables inside the Campbell
//! and sweep answers).

use crate::api::csv::{Sheet, cell, number};
use crate::api::endpoints::frequencies::answer::{FrequencyResponse, Row, Table};

/// The columns of a frequency table: which optional groups the answer has.
pub(crate) struct FrequencyColumns {
    modes: usize,
    physical: bool,
    deviations: bool,
    coupled: bool,
    labelled: bool,
    /// `bending: "both"`: each mode's flap share.
    shared: bool,
    /// The torsion columns (`docs/model.md` §14): each mode's twist share.
    twisted: bool,
}

impl FrequencyColumns {
    pub(crate) fn of(response: &FrequencyResponse) -> Self {
        let rows = || response.tables.iter().flat_map(|t| &t.rows);
        Self {
            modes: response
                .tables
                .iter()
                .map(|t| t.num_frequencies)
                .max()
                .unwrap_or(0),
            physical: response.parameters.time_scale.is_some(),
            deviations: response.reference.is_some(),
            coupled: rows().any(|r| r.mode_types.is_some()),
            labelled: rows().any(|r| r.mode_labels.is_some()),
            shared: rows().any(|r| r.flap_shares.is_some()),
            twisted: rows().any(|r| r.twist_shares.is_some()),
        }
    }

    pub(crate) fn header(&self) -> Vec<String> {
        let mut h: Vec<String> = ["method", "discretization", "dofs", "speed_ratio [-]"]
            .map(String::from)
            .to_vec();
        if self.physical {
            h.push("angular_speed [rad/s]".into());
            h.push("rpm [rev/min]".into());
        }
        let per_mode = |h: &mut Vec<String>, name: &str, unit: &str| {
            h.extend((1..=self.modes).map(|m| format!("{name}_{m} [{unit}]")));
        };
        per_mode(&mut h, "omega_bar", "-");
        if self.physical {
            per_mode(&mut h, "omega", "rad/s");
            per_mode(&mut h, "f", "Hz");
        }
        if self.deviations {
            per_mode(&mut h, "deviation", "-");
        }
        if self.coupled {
            per_mode(&mut h, "mode_type", "axial|bending");
            per_mode(&mut h, "axial_fraction", "-");
        }
        if self.labelled {
            per_mode(&mut h, "mode_label", "flap|lag|twist|axial k");
        }
        if self.shared {
            per_mode(&mut h, "flap_share", "-");
        }
        if self.twisted {
            per_mode(&mut h, "twist_share", "-");
        }
        h
    }

    pub(crate) fn row(
        &self,
        method: &str,
        discretization: &str,
        dofs: usize,
        row: &Row,
    ) -> Vec<String> {
        let mut line = vec![
            method.to_string(),
            discretization.to_string(),
            dofs.to_string(),
            number(row.speed_ratio),
        ];
        if self.physical {
            line.push(cell(row.angular_speed));
            line.push(cell(row.rpm));
        }
        let per_mode = |line: &mut Vec<String>, values: Option<&Vec<Option<f64>>>| {
            line.extend((0..self.modes).map(|m| cell(values.and_then(|v| v.get(m).copied()?))));
        };
        per_mode(&mut line, Some(&row.frequencies));
        if self.physical {
            per_mode(&mut line, row.frequencies_rad_s.as_ref());
            per_mode(&mut line, row.frequencies_hz.as_ref());
        }
        if self.deviations {
            per_mode(&mut line, row.deviations.as_ref());
        }
        if self.coupled {
            let types = row.mode_types.as_deref().unwrap_or_default();
            line.extend((0..self.modes).map(|m| types.get(m).copied().unwrap_or("").to_string()));
            let fractions = row.axial_fractions.as_deref().unwrap_or_default();
            line.extend((0..self.modes).map(|m| cell(fractions.get(m).copied())));
        }
        if self.labelled {
            let labels = row.mode_labels.as_deref().unwrap_or_default();
            line.extend((0..self.modes).map(|m| labels.get(m).cloned().unwrap_or_default()));
        }
        if self.shared {
            let shares = row.flap_shares.as_deref().unwrap_or_default();
            line.extend((0..self.modes).map(|m| cell(shares.get(m).copied())));
        }
        if self.twisted {
            let shares = row.twist_shares.as_deref().unwrap_or_default();
            line.extend((0..self.modes).map(|m| cell(shares.get(m).copied())));
        }
        line
    }
}

/// `modes=4`, `nodes=11;support_nodes=4;gauss_points=4`: a table's parameters in one cell.
pub(crate) fn discretization_cell(table: &Table) -> String {
    table
        .discretization
        .parameters()
        .iter()
        .map(|(k, v)| format!("{k}={v}"))
        .collect::<Vec<_>>()
        .join(";")
}

/// The records of a frequency answer (every table, then the reference as method
/// `reference`), each prefixed by `prefix`.
pub(crate) fn frequency_records(
    sheet: &mut Sheet,
    response: &FrequencyResponse,
    columns: &FrequencyColumns,
    prefix: &[String],
) {
    for table in &response.tables {
        let disc = discretization_cell(table);
        for row in &table.rows {
            let line = columns.row(table.method, &disc, table.dofs, row);
            sheet.record(prefix.iter().chain(&line));
        }
    }
    if let Some(reference) = &response.reference {
        let disc = format!("nodes={};support_nodes=4;gauss_points=4", reference.nodes);
        for row in &reference.rows {
            let line = columns.row("reference", &disc, 2 * reference.nodes - 2, row);
            sheet.record(prefix.iter().chain(&line));
        }
    }
}

/// A frequency answer: one line per method and speed (and the reference's, with
/// `reference: true`); deviations, mode types and axial fractions where the JSON has them.
pub fn frequencies(response: &FrequencyResponse) -> String {
    let columns = FrequencyColumns::of(response);
    let mut sheet = Sheet::new();
    sheet.record(columns.header());
    frequency_records(&mut sheet, response, &columns, &[]);
    sheet.finish()
}
