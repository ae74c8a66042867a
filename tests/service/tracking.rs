//! Modes tracked across speeds by the MAC (`docs/model.md` §11) on cases whose crossings are
//! known: the flap and lag families of a blade whose edge stiffness is above its flap
//! stiffness, and the coupled model's axial mode meeting a bending one.

use crate::figures::{Figure, table_sections};
use crate::server::*;
use serde_json::{Value, json};

fn rows(table: &Value) -> &Vec<Value> {
    table["rows"].as_array().unwrap()
}

fn labels(row: &Value) -> Vec<&str> {
    row["mode_labels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l.as_str().unwrap())
        .collect()
}

fn track<'a>(campbell: &'a Value, table: usize, label: &str) -> &'a Value {
    campbell["tracks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["table"] == table && t["label"] == label)
        .unwrap_or_else(|| panic!("a track {label} of table {table}"))
}

/// `(mode index, mac, weak)` per point.
fn points(track: &Value) -> Vec<(usize, Option<f64>, bool)> {
    track["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            (
                p["mode"].as_u64().unwrap() as usize - 1,
                p["mac"].as_f64(),
                p["weak"].as_bool().unwrap(),
            )
        })
        .collect()
}

#[tokio::test]
async fn flap_and_lag_of_a_table_cross_and_each_track_keeps_its_plane() {
    let s = Server::start().await;
    let common = json!({"beam": {"length": 10, "hub_radius": 0.5}, "sections": table_sections(),
                        "rpm_range": {"from": 0, "to": 40, "steps": 21}, "num_frequencies": 3,
                        "excitation_orders": [1, 2]});
    let with = |bending: &str| {
        let mut body = common.clone();
        body["bending"] = json!(bending);
        body
    };
    let (status, both) = s.post("/v1/campbell", &with("both")).await;
    assert_eq!(status, 200, "{both}");
    assert_conforms("CampbellResponse", &both);
    assert_eq!(both["parameters"]["bending"], "both");
    assert!((both["parameters"]["chordwise_nu"].as_f64().unwrap() - 1.2).abs() < 1e-12);
    // Each plane alone, in Hz (a table's T comes from its own stiffness column).
    let (_, flap) = s.post("/v1/campbell", &with("flapwise")).await;
    let (_, lag) = s.post("/v1/campbell", &with("chordwise")).await;
    let hz = |row: &Value, m: usize| row["frequencies_hz"][m].as_f64().unwrap();
    for (t, table) in both["tables"].as_array().unwrap().iter().enumerate() {
        let rows = rows(table);
        assert_eq!(labels(&rows[0])[..2], ["flap 1", "lag 1"]);
        assert_eq!(
            labels(rows.last().unwrap())[..2],
            ["lag 1", "flap 1"],
            "the rotation softens lag and stiffens flap: the fundamentals cross"
        );
        for (label, alone) in [("flap 1", &flap), ("lag 1", &lag)] {
            let followed = points(track(&both, t, label));
            let swapped = followed.first().unwrap().0 != followed.last().unwrap().0;
            assert!(swapped, "{label} changes place in the sorted rows");
            for (i, (m, mac, weak)) in followed.iter().enumerate() {
                assert_eq!(labels(&rows[i])[*m], label, "the track stays in its plane");
                assert!(!weak && mac.is_none_or(|v| v > 0.999), "{label}: {mac:?}");
                // The same physics solved in other dimensionless groups (ν = 1.2 on the flap
                // T, or ν = 1 on the edge T): equal to round-off times the solve's
                // conditioning (AMM's Ritz basis: 7e-12).
                let own = hz(&alone["tables"][t]["rows"][i], 0);
                assert!(
                    (hz(&rows[i], *m) - own).abs() <= 1e-10 * own,
                    "{label} at row {i} is the plane's own fundamental: {} vs {own}",
                    hz(&rows[i], *m)
                );
            }
        }
        // The MAC between the planes is zero: the crossing is a true one.
        let crossings: Vec<&Value> = both["excitation"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|e| e["crossings"].as_array().unwrap())
            .filter(|c| c["method"] == table["method"])
            .collect();
        assert!(crossings.iter().any(|c| c["label"] == "flap 1"));
        assert!(crossings.iter().any(|c| c["label"] == "lag 1"));
    }
    // The figure draws each tracked fundamental as one unbroken curve through the crossing.
    let (_, _, svg) = s
        .post_accept("/v1/campbell", "image/svg+xml", &with("both"))
        .await;
    let figure = Figure::parse(&svg);
    figure.assert_layout();
    for label in ["flap 1", "lag 1"] {
        for curve in figure.panels[0].curves.iter().filter(|c| c.label == label) {
            assert_eq!(curve.runs.len(), 1, "{label} {} unbroken", curve.method);
            assert_eq!(curve.runs[0].len(), 21);
        }
    }
    let (_, _, csv) = s
        .post_accept("/v1/campbell?table=tracks", "text/csv", &with("both"))
        .await;
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("table,method,label,speed_ratio [-],mode,omega_bar [-]"));
    assert_eq!(lines.len(), 1 + 3 * 6 * 21, "a line per track and speed");
}

/// A homogeneous beam's axial and bending modes do not interact (`K_2 = 0`): the axial mode
/// passes through the second bending mode, and its track follows it.
#[tokio::test]
async fn an_axial_mode_is_followed_through_its_crossing_with_a_bending_mode() {
    let s = Server::start().await;
    let aluminium = json!({"youngs_modulus": 7e10, "density": 2707});
    let body = |material: Value, to: f64, steps: usize, modes: usize| {
        json!({"beam": {"length": 1, "thickness": 0.2, "width": 0.05, "hub_radius": 0},
               "material": material, "coupling": "axial_bending",
               "methods": [{"method": "fem", "elements": 10}],
               "speed_range": {"from": 0, "to": to, "steps": steps}, "num_frequencies": modes})
    };
    let homogeneous = json!({"ceramic": aluminium, "metal": aluminium});
    let (status, campbell) = s
        .post("/v1/campbell", &body(homogeneous.clone(), 12.0, 13, 3))
        .await;
    assert_eq!(status, 200, "{campbell}");
    assert_conforms("CampbellResponse", &campbell);
    let rows = rows(&campbell["tables"][0]);
    assert_eq!(labels(&rows[0]), ["lag 1", "lag 2", "axial 1"]);
    assert_eq!(labels(rows.last().unwrap()), ["lag 1", "axial 1", "lag 2"]);
    let fraction = |i: usize, m: usize| rows[i]["axial_fractions"][m].as_f64().unwrap();
    let axial = points(track(&campbell, 0, "axial 1"));
    assert_eq!((axial[0].0, axial.last().unwrap().0), (2, 1));
    for (i, (m, mac, weak)) in axial.iter().enumerate() {
        assert!(fraction(i, *m) > 0.999, "the track stays on the axial mode");
        assert!(!weak && mac.is_none_or(|v| v > 0.999999), "{mac:?}");
    }
    for (i, (m, _, _)) in points(track(&campbell, 0, "lag 2")).iter().enumerate() {
        assert!(fraction(i, *m) < 1e-9, "lag 2 stays a bending mode");
    }
    // Asked for four modes, the window loses lag 3 when axial 2 comes down into it: that
    // link would join unrelated modes (MAC 0), so lag 3's track ends and axial 2's starts
    // there, its first point flagged weak, rather than one curve guessed through both.
    let (_, campbell) = s
        .post("/v1/campbell", &body(homogeneous.clone(), 20.0, 21, 4))
        .await;
    let lag3 = track(&campbell, 0, "lag 3");
    assert!(points(lag3).iter().all(|p| !p.2));
    let ended = lag3["points"].as_array().unwrap().len();
    assert!(ended < 21, "lag 3 leaves the window");
    let entering = track(&campbell, 0, "axial 2");
    assert_eq!(entering["start"], ended);
    let first = points(entering)[0];
    assert!(first.2 && first.1.unwrap() < 1e-6, "{first:?}");
    let row = &rows_of(&campbell)[ended];
    assert_eq!(labels(row)[first.0], "axial 2");
    let (_, _, svg) = s
        .post_accept(
            "/v1/campbell",
            "image/svg+xml",
            &body(homogeneous, 20.0, 21, 4),
        )
        .await;
    let figure = Figure::parse(&svg);
    let curve = |label: &str| {
        figure.panels[0]
            .curves
            .iter()
            .find(|c| c.label == label)
            .unwrap()
            .runs
            .clone()
    };
    assert_eq!(curve("lag 3"), vec![curve("lag 3")[0].clone()]);
    assert_eq!(curve("lag 3")[0].len(), ended);
    assert_eq!(
        curve("axial 2")[0].len(),
        21 - ended,
        "drawn apart from lag 3"
    );
    // A graded beam couples them (K_2 ≠ 0): the crossing becomes a veering. With steps that
    // resolve it the MAC follows the continuous branch, whose energy moves from bending to
    // axial, and says so in its labels; no link is weak.
    let (_, campbell) = s
        .post(
            "/v1/campbell",
            &body(json!({"gradient_index": 1}), 20.0, 81, 3),
        )
        .await;
    let rows = rows_of(&campbell);
    let branch = points(track(&campbell, 0, "lag 2"));
    assert!(branch.iter().all(|(m, _, weak)| *m == 1 && !weak));
    let lowest = branch.iter().filter_map(|p| p.1).fold(1.0, f64::min);
    assert!(
        lowest > 0.9 && lowest < 0.999,
        "the shapes turn at the veering: {lowest}"
    );
    let share = |i: usize| rows[i]["axial_fractions"][1].as_f64().unwrap();
    assert!(share(0) < 0.05 && share(80) > 0.9);
    assert_eq!(labels(&rows[0])[1], "lag 2");
    assert_eq!(labels(&rows[80])[1], "axial 1");
}

fn rows_of(campbell: &Value) -> Vec<Value> {
    rows(&campbell["tables"][0]).clone()
}

#[tokio::test]
async fn both_planes_answer_on_the_tables_and_are_refused_where_they_do_not_apply() {
    let s = Server::start().await;
    // A homogeneous square section (N = 0): its edge stiffness E_1 b³/12 is its flap
    // stiffness E_3 b (docs/model.md §11), so the planes bend alike.
    let body = json!({"bending": "both", "speed_ratios": [0, 5], "num_frequencies": 2,
        "material": {"gradient_index": 0}});
    let (status, response) = s.post("/v1/frequencies", &body).await;
    assert_eq!(status, 200, "{response}");
    assert_conforms("FrequencyResponse", &response);
    for table in response["tables"].as_array().unwrap() {
        assert_eq!(table["num_frequencies"], 4, "two per plane");
        for row in rows(table) {
            let mut l = labels(row);
            l.sort();
            assert_eq!(l, ["flap 1", "flap 2", "lag 1", "lag 2"]);
            // A beam that bends alike in both planes: lag is flap softened by γ²,
            // λ_lag = λ_flap − γ² (docs/model.md §2).
            let gamma = row["speed_ratio"].as_f64().unwrap();
            let at = |name: &str| {
                let m = labels(row).iter().position(|x| *x == name).unwrap();
                row["eigenvalues"][m].as_f64().unwrap()
            };
            for k in ["1", "2"] {
                let (flap, lag) = (at(&format!("flap {k}")), at(&format!("lag {k}")));
                assert!(
                    (flap - gamma * gamma - lag).abs() < 1e-9 * flap,
                    "{flap} {lag}"
                );
            }
        }
    }
    let (_, _, csv) = s.post_accept("/v1/frequencies", "text/csv", &body).await;
    let header = csv.lines().next().unwrap();
    assert!(
        header.contains("mode_label_4 [flap|lag|twist|axial k]")
            && header.ends_with("flap_share_4 [-]"),
        "{header}"
    );
    for (path, extra, pointer) in [
        ("/v1/sweeps/gradient-index", json!({}), "/bending"),
        ("/v1/frequencies", json!({"reference": true}), "/reference"),
        (
            "/v1/frequencies",
            json!({"coupling": "axial_bending"}),
            "/bending",
        ),
    ] {
        let mut b = json!({"bending": "both"});
        b.as_object_mut()
            .unwrap()
            .extend(extra.as_object().unwrap().clone());
        let (status, problem) = s.post(path, &b).await;
        assert_eq!(
            (status, problem["pointer"].as_str()),
            (422, Some(pointer)),
            "{b}"
        );
    }
}

/// The tracking constants have one home (`crates/model/src/study/tracking.rs`); the answer serves it and the
/// documents that quote it are held to it.
#[tokio::test]
async fn the_weak_link_threshold_and_tracking_stations_are_the_libraries() {
    use spinmodes_model::study::tracking::{TRACKING_STATIONS, WEAK_LINK_MAC};
    let s = Server::start().await;
    let (_, campbell) = s.post("/v1/campbell", &json!({"num_frequencies": 2})).await;
    assert_eq!(campbell["tracking"]["weak_link_mac"], WEAK_LINK_MAC);
    assert_eq!(campbell["tracking"]["stations"], TRACKING_STATIONS);
    let read = |path: &str| {
        std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path))
            .unwrap()
    };
    assert!(read("README.md").contains(&format!("a link below MAC {WEAK_LINK_MAC} ")));
    assert!(read("docs/model.md").contains(&format!("MAC is below {WEAK_LINK_MAC} ")));
    assert!(
        read("openapi.yaml").contains(&format!("sampled for the MAC ({TRACKING_STATIONS}, or"))
    );
}
