//! Mode tracking across speeds by the modal assurance criterion (`docs/model.md` §11), so that
//! a Campbell curve follows one physical mode through crossings and veerings rather than the
//! n-th lowest eigenvalue.
//!
//! Each mode is a [`ModeVector`] ([`crate::mac`]): its shape in coordinates where the plain inner product is
//! the mass-weighted one (`∫ m w_a w_b dβ + μ w_a(1) w_b(1)` for a bending shape; `qᵀ M q` for
//! a coupled mode, in the coordinates `Lᵀ q` of `M = L Lᵀ`). A gyroscopic mode's shape is
//! complex. The MAC of two modes is `|ψ_aᴴ ψ_b|² / ((ψ_aᴴ ψ_a)(ψ_bᴴ ψ_b))`, the classical
//! `(aᵀb)² / ((aᵀa)(bᵀb))` for real ones, unchanged by a complex factor on either. Modes of
//! different planes (`block`: flap, lag) are orthogonal by construction: their MAC is zero.
//!
//! Neighbouring speeds are linked greedily: the pair of largest MAC first, then the largest
//! among the rest. A link whose MAC is below [`WEAK_LINK_MAC`] is not trusted: the shapes
//! changed too much between the two speeds to say which mode is which (a veering sampled too
//! coarsely, or a mode entering the solved window from above as another leaves it). The
//! track ends there, and a new one starts at that speed under the mode's own label, its first
//! point flagged weak with the MAC that failed; the figures do not join the two.

use crate::mac::{ModeVector, mac};
use crate::problem::Bending;
use crate::profile::Profile;
use crate::study::{MethodTable, ModalRow, mode_type};

/// Links with a MAC below this are weak: flagged in the answers and not drawn as a line.
pub const WEAK_LINK_MAC: f64 = 0.8;

/// Stations at which a Campbell diagram samples bending shapes for tracking when the request
/// asks for no shapes of its own.
pub const TRACKING_STATIONS: usize = 61;

/// Quadrature weights of the mass inner product at `stations` evenly spaced stations: the
/// trapezoidal rule times the section's relative mass `m(β)`, plus the tip mass `μ` at the
/// tip.
pub fn shape_weights(stations: usize, profile: &Profile, tip_mass_ratio: f64) -> Vec<f64> {
    let beta = crate::solve::stations(stations);
    let h = if stations > 1 {
        1.0 / (stations - 1) as f64
    } else {
        1.0
    };
    beta.iter()
        .enumerate()
        .map(|(j, &b)| {
            let end = j == 0 || j + 1 == stations;
            let w = if end { 0.5 * h } else { h } * profile.mass(b);
            if j + 1 == stations {
                w + tip_mass_ratio
            } else {
                w
            }
        })
        .collect()
}

/// What each mode of a row is, family by family: `"flap 2"` is the second-lowest flapwise
/// mode at that speed, `"lag 1"` the lowest chordwise (in-plane) one, `"axial 1"` the lowest
/// mode of a coupled model whose kinetic energy is mostly axial.
pub fn mode_labels(row: &ModalRow, bending: Bending) -> Vec<String> {
    let kinds: Vec<&'static str> = (0..row.eigenvalues.len())
        .map(|m| {
            if let (Some(t), Some(f), Some(a)) =
                (&row.twist_shares, &row.flap_shares, &row.axial_fractions)
            {
                // §14: the field with the largest share of the kinetic energy.
                let shares = [1.0 - f[m] - t[m] - a[m], f[m], t[m], a[m]];
                let k = (0..4)
                    .max_by(|&i, &j| shares[i].total_cmp(&shares[j]))
                    .unwrap_or(0);
                crate::torsion::system::FIELDS[k]
            } else if let Some(families) = &row.families {
                family_name(families[m])
            } else if let Some(a) = &row.axial_fractions {
                match mode_type(a[m]) {
                    "axial" => "axial",
                    _ => family_name(bending),
                }
            } else {
                family_name(bending)
            }
        })
        .collect();
    let mut counts: Vec<(&str, usize)> = Vec::new();
    kinds
        .iter()
        .map(|&kind| {
            let n = match counts.iter_mut().find(|(k, _)| *k == kind) {
                Some((_, n)) => {
                    *n += 1;
                    *n
                }
                None => {
                    counts.push((kind, 1));
                    1
                }
            };
            format!("{kind} {n}")
        })
        .collect()
}

/// `"flap"` or `"lag"`.
pub fn family_name(bending: Bending) -> &'static str {
    match bending {
        Bending::Flapwise => "flap",
        Bending::Chordwise => "lag",
        // A coupled row names each mode by its flap share (`families`); this is its plane.
        Bending::FlapLag => "bending",
    }
}

/// One speed's link of a track.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// The mode's index in that speed's row.
    pub mode: usize,
    /// The MAC with the track's mode at the previous speed (`None` at the first speed).
    pub mac: Option<f64>,
    /// `mac < WEAK_LINK_MAC`.
    pub weak: bool,
}

/// One mode followed across the speeds.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// The mode's label at its first speed ([`mode_labels`]).
    pub label: String,
    /// The index of its first speed.
    pub start: usize,
    /// One link per speed from `start`, in speed order, until the track ends (at the last
    /// speed, or before a weak link).
    pub links: Vec<Link>,
}

/// Follows every mode of the first speed across the rest: at each step the greedy
/// largest-MAC assignment between the previous speed's modes and the next one's; a weak link
/// ends a track and starts a new one (module docs). `labels` are each row's
/// [`mode_labels`].
pub fn track(rows: &[Vec<ModeVector>], labels: &[Vec<String>]) -> Vec<Track> {
    let Some(first) = rows.first() else {
        return Vec::new();
    };
    let label = |row: usize, m: usize| {
        labels
            .get(row)
            .and_then(|l| l.get(m))
            .cloned()
            .unwrap_or_else(|| format!("mode {}", m + 1))
    };
    let mut tracks: Vec<Track> = (0..first.len())
        .map(|m| Track {
            label: label(0, m),
            start: 0,
            links: vec![Link {
                mode: m,
                mac: None,
                weak: false,
            }],
        })
        .collect();
    // The tracks still running, by index into `tracks`.
    let mut active: Vec<usize> = (0..tracks.len()).collect();
    for (step, pair) in rows.windows(2).enumerate() {
        let (before, after) = (&pair[0], &pair[1]);
        // (MAC, track slot, mode at the next speed, mode at this one).
        let mut candidates: Vec<(f64, usize, usize, usize)> = Vec::new();
        for (t, &index) in active.iter().enumerate() {
            let from = tracks[index].links.last().map_or(t, |l| l.mode);
            let Some(a) = before.get(from) else { continue };
            for (j, b) in after.iter().enumerate() {
                candidates.push((mac(a, b), t, j, from));
            }
        }
        // Largest MAC first; ties to the nearer index, then the lower track (deterministic).
        candidates.sort_by(|x, y| {
            y.0.total_cmp(&x.0)
                .then_with(|| x.3.abs_diff(x.2).cmp(&y.3.abs_diff(y.2)))
                .then_with(|| x.1.cmp(&y.1))
        });
        let mut taken_track = vec![false; active.len()];
        let mut taken_mode = vec![false; after.len()];
        let mut chosen: Vec<Option<(usize, f64)>> = vec![None; active.len()];
        for (value, t, j, _) in candidates {
            if !taken_track[t] && !taken_mode[j] {
                taken_track[t] = true;
                taken_mode[j] = true;
                chosen[t] = Some((j, value));
            }
        }
        let row = step + 1;
        for (slot, choice) in active.iter_mut().zip(chosen) {
            // Every track has a partner while the rows have equal lengths (they do: one
            // table's rows all hold its `num_frequencies`); a row with fewer modes ends the
            // tracks left over, which start again as weak links to nothing.
            let (mode, value) = choice.unwrap_or((0, 0.0));
            let link = Link {
                mode,
                mac: Some(value),
                weak: value < WEAK_LINK_MAC,
            };
            if link.weak {
                tracks.push(Track {
                    label: label(row, mode),
                    start: row,
                    links: vec![link],
                });
                *slot = tracks.len() - 1;
            } else {
                tracks[*slot].links.push(link);
            }
        }
    }
    tracks
}

/// The tracks of one solved table: bending shapes weighted by [`shape_weights`] (one block
/// per family), coupled modes by their own vectors. `None` when the rows carry neither.
pub fn track_table(
    table: &MethodTable,
    bending: Bending,
    profile: &Profile,
    tip_mass_ratio: f64,
) -> Option<Vec<Track>> {
    let first = table.rows.first()?;
    let vectors: Vec<Vec<ModeVector>> = if first.vectors.is_some() {
        table
            .rows
            .iter()
            .map(|r| r.vectors.clone().unwrap_or_default())
            .collect()
    } else {
        let stations = first.shapes.as_ref()?.first()?.len();
        let weights = shape_weights(stations, profile, tip_mass_ratio);
        table
            .rows
            .iter()
            .map(|r| {
                let shapes = r.shapes.as_deref().unwrap_or_default();
                shapes
                    .iter()
                    .enumerate()
                    .map(|(m, w)| {
                        let block = r
                            .families
                            .as_ref()
                            .map_or(0, |f| usize::from(f[m] == Bending::Chordwise));
                        ModeVector::from_shape(block, w, &weights)
                    })
                    .collect()
            })
            .collect()
    };
    let labels: Vec<Vec<String>> = table.rows.iter().map(|r| mode_labels(r, bending)).collect();
    Some(track(&vectors, &labels))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mac_is_the_classical_one_for_real_modes_and_zero_across_planes() {
        let a = ModeVector::real(0, vec![1.0, 2.0, 2.0]);
        let b = ModeVector::real(0, vec![2.0, 0.0, 1.0]);
        // (aᵀb)² / (|a|²|b|²) = 16 / (9 · 5).
        assert!((mac(&a, &b) - 16.0 / 45.0).abs() < 1e-15);
        assert!((mac(&a, &a) - 1.0).abs() < 1e-15);
        let other_plane = ModeVector::real(1, vec![1.0, 2.0, 2.0]);
        assert_eq!(mac(&a, &other_plane), 0.0);
    }

    #[test]
    fn a_complex_mode_matches_itself_whatever_its_phase() {
        let (re, im) = (vec![1.0, 0.5, 1.0, 0.0], vec![0.0, 1.0, 0.2, -1.0]);
        let a = ModeVector::complex(0, re.clone(), im.clone());
        // The same mode times 3 e^{0.3 i}.
        let (c, s) = (3.0 * 0.3f64.cos(), 3.0 * 0.3f64.sin());
        let b = ModeVector::complex(
            0,
            re.iter().zip(&im).map(|(r, i)| c * r - s * i).collect(),
            re.iter().zip(&im).map(|(r, i)| s * r + c * i).collect(),
        );
        assert!((mac(&a, &b) - 1.0).abs() < 1e-14);
        // Its conjugate is another mode (the other sense of whirl), unless it is real.
        let conjugate = ModeVector::complex(0, re.clone(), im.iter().map(|x| -x).collect());
        assert!(mac(&a, &conjugate) < 0.9);
        // A circular mode against one of its real parts: half.
        let circular = ModeVector::complex(0, vec![1.0, 0.0], vec![0.0, 1.0]);
        assert!((mac(&circular, &ModeVector::real(0, vec![1.0, 0.0])) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn tracks_follow_shapes_through_a_swap_and_flag_an_unrelated_link() {
        let e = |i: usize| {
            let mut v = vec![0.0; 3];
            v[i] = 1.0;
            ModeVector::real(0, v)
        };
        // Speed 0: modes e0, e1; speed 1: swapped; speed 2: e1 and a new e2.
        let rows = vec![vec![e(0), e(1)], vec![e(1), e(0)], vec![e(1), e(2)]];
        let row = |a: &str, b: &str| vec![a.to_string(), b.to_string()];
        let labels = [
            row("lag 1", "lag 2"),
            row("lag 2", "lag 1"),
            row("lag 2", "axial 1"),
        ];
        let tracks = track(&rows, &labels);
        let modes: Vec<(usize, Vec<usize>)> = tracks
            .iter()
            .map(|t| (t.start, t.links.iter().map(|l| l.mode).collect()))
            .collect();
        // lag 1 (e0) ends where e0 leaves; e2 starts its own track, linked weakly.
        assert_eq!(modes, [(0, vec![0, 1]), (0, vec![1, 0, 0]), (2, vec![1])]);
        assert_eq!(tracks[0].links[1].mac, Some(1.0));
        assert!(!tracks[1].links[2].weak && tracks[2].links[0].weak);
        assert_eq!(
            (tracks[2].label.as_str(), tracks[2].links[0].mac),
            ("axial 1", Some(0.0))
        );
    }
}
