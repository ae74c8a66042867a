//! The contract's facts, each held to its one home: object-valued fields refuse arrays on every
//! endpoint (the rule is on the types), `openapi.yaml`'s defaults are what the server does and a
//! default-constructed request of every operation is accepted, its limits are `Limits`, and the
//! HTTP conventions (q-values, `Vary`, CORS, metrics HELP lines), the CSV forms and the echoed
//! speeds behave as documented. Each test here failed before the reshaping of issue #12.

use serde_json::{Map, Value, json};
use spinmodes::api::limits::Limits;

use crate::server::*;

/// The request schema of each study endpoint and the transient.
const OPERATIONS: [(&str, &str); 6] = [
    ("/v1/frequencies", "FrequencyRequest"),
    ("/v1/campbell", "CampbellRequest"),
    ("/v1/sweeps/gradient-index", "SweepRequest"),
    ("/v1/mode-shapes", "ModeShapesRequest"),
    ("/v1/transient", "TransientRequest"),
    ("/v1/sweeps/slenderness", "SlendernessSweepRequest"),
];

/// Follows a `$ref` within the spec.
fn resolve<'a>(spec: &'a Value, schema: &'a Value) -> &'a Value {
    match schema.get("$ref").and_then(Value::as_str) {
        Some(r) => {
            let name = r.rsplit('/').next().unwrap();
            &spec["components"]["schemas"][name]
        }
        None => schema,
    }
}

/// JSON pointers of every object-valued field under `schema` (array items as `/0`), each
/// with the smallest valid body that reaches it with an array in its place.
fn object_fields(spec: &Value, schema: &Value, at: &str, out: &mut Vec<(String, Value)>) {
    let schema = resolve(spec, schema);
    let Some(props) = schema.get("properties").and_then(Value::as_object) else {
        return;
    };
    for (name, prop) in props {
        let prop = resolve(spec, prop);
        let pointer = format!("{at}/{name}");
        if prop.get("type") == Some(&json!("object")) {
            out.push((pointer.clone(), Value::Null));
            object_fields(spec, prop, &pointer, out);
        } else if prop.get("type") == Some(&json!("array"))
            && resolve(spec, &prop["items"]).get("type") == Some(&json!("object"))
        {
            out.push((format!("{pointer}/0"), Value::Null));
        }
    }
}

/// A body with an array at `pointer` and, on the way there, the smallest objects and arrays
/// (a `methods` item is `{"method": "fem"}` around a nested array).
fn body_with_array_at(pointer: &str) -> Value {
    let tokens: Vec<&str> = pointer.split('/').skip(1).collect();
    fn build(tokens: &[&str]) -> Value {
        match tokens {
            [] => json!([1, 2, 3]),
            [index, rest @ ..] if index.parse::<usize>().is_ok() => Value::Array(vec![build(rest)]),
            [name, rest @ ..] => {
                let mut map = Map::new();
                map.insert(name.to_string(), build(rest));
                Value::Object(map)
            }
        }
    }
    build(&tokens)
}

#[tokio::test]
async fn an_array_in_place_of_any_object_is_refused_naming_it() {
    let s = Server::start().await;
    let spec = spec();
    for (path, schema_name) in OPERATIONS {
        let schema = &spec["components"]["schemas"][schema_name];
        let mut fields = Vec::new();
        object_fields(&spec, schema, "", &mut fields);
        assert!(
            fields.iter().any(|(p, _)| p == "/beam"),
            "{schema_name}: {fields:?}"
        );
        for (pointer, _) in fields {
            let body = body_with_array_at(&pointer);
            let (status, problem) = s.post(path, &body).await;
            assert_eq!(status, 422, "{path} {pointer}: {problem}");
            assert_eq!(problem["pointer"], json!(pointer), "{path}: {problem}");
            assert!(
                problem["detail"]
                    .as_str()
                    .unwrap()
                    .contains("a JSON object"),
                "{problem}"
            );
        }
        let (status, problem) = s.post(path, &json!([1, 2])).await;
        assert_eq!(
            (status, problem["pointer"].clone()),
            (422, json!("")),
            "{path}"
        );
    }
    // The case of the issue: a range read positionally.
    let (status, problem) = s
        .post("/v1/campbell", &json!({"rpm_range": [0, 600, 3]}))
        .await;
    assert_eq!(status, 422);
    assert_eq!(problem["pointer"], "/rpm_range");
}

/// An answer without its `cache` fields (hit or miss depends on what came before).
fn without_cache(mut value: Value) -> Value {
    match &mut value {
        Value::Object(map) => {
            map.remove("cache");
            for v in map.values_mut() {
                *v = without_cache(v.take());
            }
        }
        Value::Array(items) => {
            for v in items.iter_mut() {
                *v = without_cache(v.take());
            }
        }
        _ => {}
    }
    value
}

/// The body a client generated from the spec sends when every field is left at its default:
/// each property that declares a `default`, recursively for objects it must then build.
fn defaults_body(spec: &Value, schema: &Value) -> Value {
    let schema = resolve(spec, schema);
    let mut body = Map::new();
    for (name, prop) in schema["properties"].as_object().unwrap() {
        if let Some(d) = prop.get("default") {
            body.insert(name.clone(), d.clone());
        }
    }
    Value::Object(body)
}

#[tokio::test]
async fn a_default_constructed_request_of_every_operation_is_accepted() {
    let s = Server::start().await;
    let spec = spec();
    for (path, schema_name) in OPERATIONS {
        let body = defaults_body(&spec, &spec["components"]["schemas"][schema_name]);
        let (status, answer) = s.post(path, &body).await;
        assert_eq!(status, 200, "{path} {body}: {answer}");
        // No Accept header (a generated client's): JSON on every endpoint.
        let r = s.client.post(s.url(path)).json(&body).send().await.unwrap();
        assert_eq!(r.headers()["content-type"], "application/json", "{path}");
        let plain: Value = r.json().await.unwrap();
        assert_eq!(without_cache(plain), without_cache(answer), "{path}");
    }
}

/// Issue 25 item 1: what a client generated from the spec sends for a section-table request
/// built with its constructors (`Beam(length=61.5, hub_radius=1.5)`: every declared default of
/// `Beam` filled in, and of the request itself) is accepted, and answers both planes of the
/// table (`bending` absent: the planes the table gives). Before, `Beam`'s width and thickness
/// defaults were sent and refused: `/beam/width: does not apply with a section table`.
#[tokio::test]
async fn a_generated_clients_section_table_request_is_accepted() {
    let s = Server::start().await;
    let spec = spec();
    let schemas = &spec["components"]["schemas"];
    let blade: Value =
        serde_json::from_str(include_str!("../../examples/nrel5mw_blade.json")).unwrap();
    for (path, schema) in &OPERATIONS[..4] {
        if *schema == "SweepRequest" {
            continue; // no table on the gradient-index sweep
        }
        let mut body = defaults_body(&spec, &schemas[schema]);
        let mut beam = defaults_body(&spec, &schemas["Beam"]);
        beam["length"] = json!(61.5);
        beam["hub_radius"] = json!(1.5);
        body["beam"] = beam;
        body["sections"] = blade["sections"].clone();
        body["rpm"] = json!([0, 12.1]);
        let (status, answer) = s.post(path, &body).await;
        assert_eq!(status, 200, "{path} {body}: {answer}");
        let labels = answer.to_string();
        assert!(
            labels.contains("flap 1") && labels.contains("lag 1"),
            "{path}: {labels:.300}"
        );
    }
}

/// Every `default` a request schema declares is the server's: the same value as
/// `/v1/methods`' defaults, and the same answer as the field left out.
#[tokio::test]
async fn openapi_defaults_are_the_servers() {
    let s = Server::start().await;
    let methods: Value = s.get_json("/v1/methods").await;
    let served = &methods["defaults"];
    let spec = spec();
    let schemas = &spec["components"]["schemas"];
    let check = |schema: &str, property: &str, expected: &Value| {
        let declared = &schemas[schema]["properties"][property]["default"];
        assert_eq!(declared, expected, "{schema}.{property}");
    };
    for field in ["length", "hub_radius", "tip_mass"] {
        check("Beam", field, &served["beam"][field]);
    }
    // Width and thickness do not apply with a section table: no schema default (a client
    // would send it), the server's fallback in the description.
    for field in ["width", "thickness"] {
        let prop = &schemas["Beam"]["properties"][field];
        assert!(prop.get("default").is_none(), "Beam.{field}");
        let fallback = served["beam"][field].as_f64().unwrap().to_string();
        let text = prop["description"].as_str().unwrap();
        assert!(text.contains(&fallback), "Beam.{field}: {text}");
    }
    check(
        "Material",
        "gradient_index",
        &served["material"]["gradient_index"],
    );
    check(
        "Material",
        "bending_axis",
        &served["material"]["bending_axis"],
    );
    check("Material", "law", &served["material"]["law"]);
    let distribution = &schemas["Material"]["properties"]["porosity"]["properties"]["distribution"];
    assert_eq!(
        distribution["default"],
        served["material"]["porosity_distribution"]
    );
    for field in ["width_ratio", "thickness_ratio"] {
        check("Taper", field, &served["beam"]["taper"][field]);
    }
    for field in ["nu", "hub_ratio", "tip_mass_ratio", "pitch", "precone"] {
        check("Dimensionless", field, &served["dimensionless"][field]);
    }
    for field in ["pitch", "precone"] {
        check("Beam", field, &served["beam"][field]);
    }
    // Poisson's ratio is refused beside temperature_coefficients: no schema default (a client
    // would send it), the server's in the description.
    let nu = &schemas["Constituent"]["properties"]["poisson_ratio"];
    assert!(nu.get("default").is_none());
    let text = nu["description"].as_str().unwrap();
    assert!(
        text.contains(&format!("absent, {}", served["poisson_ratio"])),
        "{text}"
    );
    // The sweeps' default points, in their descriptions and the README.
    let listed = |key: &str| {
        let values: Vec<String> = served[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap().to_string())
            .collect();
        format!("[{}]", values.join(", "))
    };
    let ratios = &schemas["SlendernessSweepRequest"]["properties"]["slenderness_ratios"];
    let text = ratios["description"].as_str().unwrap();
    assert!(
        text.contains(&format!("default {}", listed("slenderness_ratios"))),
        "{text}"
    );
    let sweep = spec["paths"]["/v1/sweeps/slenderness"]["post"]["description"]
        .as_str()
        .unwrap();
    assert!(
        sweep.contains(&format!("default {}", listed("slenderness_ratios"))),
        "{sweep}"
    );
    let readme = include_str!("../../README.md");
    let ends = served["slenderness_ratios"].as_array().unwrap();
    let (first, last) = (
        ends[0].as_f64().unwrap(),
        ends[ends.len() - 1].as_f64().unwrap(),
    );
    let span = format!("default {first} to {last}");
    assert!(readme.contains(&span), "README: {span}");
    // The shear factor is refused without theory timoshenko: no schema default, the
    // server's in the description (5/6).
    let k = &schemas["Beam"]["properties"]["shear_factor"];
    assert!(k.get("default").is_none());
    assert_eq!(served["shear_factor"].as_f64(), Some(5.0 / 6.0));
    assert!(k["description"].as_str().unwrap().contains("absent, 5/6"));
    // Twist (a table gives it per row) and the edge ratio (both planes only) have no schema
    // default, which a client would send; the server's fallback is in the description.
    for (schema, field, value) in [
        ("Beam", "twist", &served["beam"]["twist"]),
        ("Dimensionless", "twist", &served["dimensionless"]["twist"]),
        (
            "Dimensionless",
            "edge_ratio",
            &served["dimensionless"]["edge_ratio"],
        ),
    ] {
        let prop = &schemas[schema]["properties"][field];
        assert!(prop.get("default").is_none(), "{schema}.{field}");
        let fallback = value.as_f64().unwrap().to_string();
        let text = prop["description"].as_str().unwrap();
        assert!(
            text.contains(&format!("absent, {fallback}")),
            "{schema}.{field}: {text}"
        );
    }
    // The served defaults are the one typed value, as is.
    assert_eq!(
        served,
        &serde_json::to_value(spinmodes::api::defaults::Defaults::served()).unwrap()
    );
    for (schema, _) in OPERATIONS.iter().map(|(_, s)| (*s, ())) {
        let props = schemas[schema]["properties"].as_object().unwrap();
        for (name, prop) in props {
            let Some(declared) = prop.get("default") else {
                continue;
            };
            let key = match (schema, name.as_str()) {
                ("ModeShapesRequest", "mode_shape_stations") => "mode_shapes_endpoint_stations",
                (_, other) => other,
            };
            assert_eq!(declared, &served[key], "{schema}.{name}");
        }
        assert!(
            props
                .get("mode_shape_stations")
                .is_none_or(|p| schema == "ModeShapesRequest" || p.get("default").is_none()),
            "{schema}: a stations default would be sent without mode_shapes"
        );
    }
    let method = &schemas["Method"]["oneOf"];
    let served_methods = methods["methods"].as_array().unwrap();
    for variant in method.as_array().unwrap() {
        let name = variant["properties"]["method"]["const"].as_str().unwrap();
        let served = served_methods.iter().find(|m| m["method"] == name).unwrap();
        for (param, prop) in variant["properties"].as_object().unwrap() {
            if param == "method" {
                continue;
            }
            let p = &served["parameters"][param];
            assert_eq!(prop["default"], p["default"], "{name}.{param}");
            assert_eq!(prop["maximum"], p["maximum"], "{name}.{param}");
            assert_eq!(prop["minimum"], p["minimum"], "{name}.{param}");
        }
    }
    // The bending planes: the served list is each study schema's enum (the sweep, one plane at
    // a time, all but "both"), and each served name is taken where the schema says it is.
    let planes: Vec<&str> = methods["bending"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b.as_str().unwrap())
        .collect();
    for (path, schema) in &OPERATIONS[..4] {
        let declared: Vec<&str> = schemas[schema]["properties"]["bending"]["enum"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| b.as_str().unwrap())
            .collect();
        let want: Vec<&str> = if *schema == "SweepRequest" {
            planes.iter().copied().filter(|b| *b != "both").collect()
        } else {
            planes.clone()
        };
        assert_eq!(declared, want, "{schema}.bending");
        for name in &planes {
            let (status, body) = s
                .post(path, &json!({"bending": name, "speed_ratios": [1]}))
                .await;
            assert_eq!(
                status == 200,
                declared.contains(name),
                "{path} {name}: {body}"
            );
        }
    }
    // A default sent explicitly answers as the field left out.
    let sent = defaults_body(&spec, &schemas["FrequencyRequest"]);
    let (_, with) = s.post("/v1/frequencies", &sent).await;
    let (_, without) = s.post("/v1/frequencies", &json!({})).await;
    assert_eq!(without_cache(with), without_cache(without));
}

/// `Limits` is the one list: `/v1/methods` serves it, `openapi.yaml` declares each limit with
/// its default and names the same in its request schemas' bounds.
#[tokio::test]
async fn every_limit_is_served_and_declared_with_its_value() {
    let s = Server::start().await;
    let methods: Value = s.get_json("/v1/methods").await;
    let limits = serde_json::to_value(Limits::default()).unwrap();
    assert_eq!(methods["limits"], limits);
    let spec = spec();
    let declared = &spec["components"]["schemas"]["MethodsResponse"]["properties"]["limits"];
    let names: Vec<&String> = limits.as_object().unwrap().keys().collect();
    let required: Vec<String> = declared["required"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    assert_eq!(
        names,
        required.iter().collect::<Vec<_>>(),
        "openapi.yaml's list of limits"
    );
    for (name, value) in limits.as_object().unwrap() {
        let d = &declared["properties"][name]["default"];
        assert_eq!(d.as_f64(), value.as_f64(), "{name}");
    }
    let schemas = &spec["components"]["schemas"];
    let l = Limits::default();
    for schema in [
        "FrequencyRequest",
        "CampbellRequest",
        "SweepRequest",
        "ModeShapesRequest",
    ] {
        let p = &schemas[schema]["properties"];
        assert_eq!(
            p["num_frequencies"]["maximum"],
            json!(l.model.max_num_frequencies)
        );
        assert_eq!(
            p["mode_shape_stations"]["maximum"],
            json!(l.model.max_mode_shape_stations)
        );
        assert_eq!(p["methods"]["maxItems"], json!(l.service.max_methods));
    }
    assert_eq!(
        schemas["SpeedList"]["maxItems"],
        json!(l.service.max_speeds),
        "SpeedList"
    );
    let d = &schemas["Dimensionless"]["properties"];
    assert_eq!(d["nu"]["minimum"].as_f64(), Some(l.model.min_nu));
    assert_eq!(d["nu"]["maximum"].as_f64(), Some(l.model.max_nu));
    assert_eq!(
        d["hub_ratio"]["maximum"].as_f64(),
        Some(l.model.max_hub_ratio)
    );
    assert_eq!(
        d["tip_mass_ratio"]["maximum"].as_f64(),
        Some(l.model.max_tip_mass_ratio)
    );
    for table in ["SectionTable", "RelativeSectionTable"] {
        assert_eq!(
            schemas[table]["maxItems"],
            json!(l.model.max_sections),
            "{table}"
        );
    }
    assert_eq!(
        schemas["Beam"]["properties"]["springs"]["maxItems"],
        json!(l.model.max_sections),
        "Beam.springs"
    );
    for field in ["width_ratio", "thickness_ratio"] {
        let p = &schemas["Taper"]["properties"][field];
        assert_eq!(
            p["maximum"].as_f64(),
            Some(l.model.max_taper_ratio),
            "Taper.{field}"
        );
    }
    // The angles of docs/model.md §11 where each is read.
    let rows = |table: &str| schemas[table]["items"]["properties"].clone();
    for (at, properties) in [
        ("Beam", schemas["Beam"]["properties"].clone()),
        ("Dimensionless", d.clone()),
        ("SectionTable", rows("SectionTable")),
        ("RelativeSectionTable", rows("RelativeSectionTable")),
    ] {
        for (field, most) in [
            ("pitch", l.model.max_angle_degrees),
            ("twist", l.model.max_angle_degrees),
            ("precone", l.model.max_precone_degrees),
        ] {
            let p = &properties[field];
            if p.is_null() && at.ends_with("Table") && field != "twist" {
                continue; // a table's rows give twist only
            }
            assert_eq!(p["maximum"].as_f64(), Some(most), "{at}.{field}");
            assert_eq!(p["minimum"].as_f64(), Some(-most), "{at}.{field}");
        }
    }
    let n = &schemas["Material"]["properties"]["gradient_index"];
    assert_eq!(n["maximum"].as_f64(), Some(l.model.max_gradient_index));
    let orders = &schemas["CampbellRequest"]["properties"]["excitation_orders"];
    assert_eq!(orders["maxItems"], json!(l.service.max_excitation_orders));
    assert_eq!(
        orders["items"]["maximum"].as_f64(),
        Some(l.service.max_excitation_order)
    );
    let readme = include_str!("../../README.md");
    for (name, value) in [
        ("speeds per request", l.service.max_speeds.to_string()),
        (
            "frequencies per speed",
            l.model.max_num_frequencies.to_string(),
        ),
        ("methods per request", l.service.max_methods.to_string()),
        ("physical ranges", format!("{:e}", l.model.min_nu)),
        ("physical ranges", format!("{:e}", l.model.max_nu)),
        ("physical ranges", format!("≤ {}", l.model.max_hub_ratio)),
        (
            "client request id",
            format!("{} bytes", l.service.max_request_id_bytes),
        ),
        (
            "Request heads over",
            format!("{} KiB", l.service.max_header_bytes / 1024),
        ),
        (
            "Request heads over",
            format!("{} header lines", l.service.max_header_lines),
        ),
        (
            "section tables",
            format!("at most {:e} times", l.model.max_section_ratio),
        ),
        (
            "- angles:",
            format!("at most {}° in magnitude", l.model.max_angle_degrees),
        ),
        (
            "- angles:",
            format!("precone at most {}°", l.model.max_precone_degrees),
        ),
        (
            "excitation orders / gradient indices",
            format!("at most {}", l.service.max_excitation_order),
        ),
    ] {
        let line = readme
            .lines()
            .find(|line| line.contains(name))
            .unwrap_or_else(|| panic!("README has no limit line {name}"));
        assert!(line.contains(&value), "README: {line}");
    }
}

#[tokio::test]
async fn accept_q_values_vary_and_cors() {
    let s = Server::start().await;
    let post = |accept: &'static str| {
        s.client
            .post(s.url("/v1/frequencies"))
            .header("accept", accept)
            .json(&json!({"speed_ratios": [1]}))
            .send()
    };
    let refused = post("text/csv;q=0").await.unwrap();
    assert_eq!(refused.status(), 406);
    let json_preferred = post("text/csv;q=0.5, application/json").await.unwrap();
    assert_eq!(json_preferred.headers()["content-type"], "application/json");
    assert_eq!(json_preferred.headers()["vary"], "accept");
    let csv = post("application/json;q=0.1, text/csv").await.unwrap();
    assert!(
        csv.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with("text/csv")
    );
    let preflight = s
        .client
        .request(reqwest::Method::OPTIONS, s.url("/v1/frequencies"))
        .header("origin", "https://example.org")
        .header("access-control-request-method", "POST")
        .header("access-control-request-headers", "content-type")
        .send()
        .await
        .unwrap();
    assert_eq!(preflight.status(), 200);
    assert_eq!(preflight.headers()["access-control-allow-origin"], "*");
    let cross = s
        .client
        .post(s.url("/v1/frequencies"))
        .header("origin", "https://example.org")
        .json(&json!({}))
        .send()
        .await
        .unwrap();
    assert_eq!(cross.headers()["access-control-allow-origin"], "*");
}

#[tokio::test]
async fn metrics_have_help_lines_and_one_meaning_per_label() {
    let s = Server::start().await;
    s.post("/v1/frequencies", &json!({})).await;
    let text = s.get_text("/metrics").await;
    for series in [
        "spinmodes_http_requests_total",
        "spinmodes_http_request_duration_seconds",
        "spinmodes_cache_misses_total",
        "spinmodes_solve_seconds",
    ] {
        assert!(
            text.contains(&format!("# HELP {series} ")),
            "{series}: {text}"
        );
    }
    assert!(
        !text.contains("method=\"fem\""),
        "`method` is the HTTP verb only"
    );
    assert!(text.contains("discretization=\"fem\""), "{text}");
}

#[tokio::test]
async fn speeds_are_echoed_as_sent() {
    let s = Server::start().await;
    let (status, body) = s
        .post("/v1/frequencies", &json!({"rpm": [250, 300, 7.3]}))
        .await;
    assert_eq!(status, 200);
    let row = &body["tables"][0]["rows"][0];
    assert_eq!(row["rpm"], json!(250.0), "{row}");
    assert_eq!(body["tables"][0]["rows"][2]["rpm"], json!(7.3));
    let (_, body) = s
        .post("/v1/frequencies", &json!({"angular_speeds": [0.3]}))
        .await;
    assert_eq!(body["tables"][0]["rows"][0]["angular_speed"], json!(0.3));
}

#[tokio::test]
async fn mode_shapes_refuse_axes_and_say_what_their_scaling_is() {
    let s = Server::start().await;
    let (status, problem) = s
        .post("/v1/mode-shapes", &json!({"axes": {"frequency": "hz"}}))
        .await;
    assert_eq!(status, 422);
    assert_eq!(problem["pointer"], "/axes");
    let (status, body) = s
        .post("/v1/mode-shapes", &json!({"speed_ratios": [5]}))
        .await;
    assert_eq!(status, 200);
    let units = body["units"]["mode_shapes"].as_str().unwrap();
    assert!(
        units.contains("w/w(L)") && !units.contains("mass-normalised"),
        "{units}"
    );
}

/// Parses CSV text as pandas would (RFC 4180): header and records.
fn read_csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header = reader.headers().unwrap().iter().map(String::from).collect();
    let records = reader
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect();
    (header, records)
}

fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"))
}

#[tokio::test]
async fn csv_forms_carry_what_the_json_carries_in_plain_numbers() {
    let s = Server::start().await;
    // The transient: as many fields per line as the header names, foreshortening included.
    let body = json!({"methods": [{"method": "fem", "elements": 4}], "samples": 11,
                      "models": ["first_order"], "spin_up": {"duration": 2}});
    let (_, _, text) = s.post_accept("/v1/transient", "text/csv", &body).await;
    let (_, json_body) = s.post("/v1/transient", &body).await;
    let (header, records) = read_csv(&text);
    assert_eq!(header.len(), 7);
    let fs = column(&header, "tip_foreshortening [m]");
    for (record, expected) in records.iter().zip(
        json_body["histories"][0]["tip_foreshortening"]
            .as_array()
            .unwrap(),
    ) {
        assert_eq!(record.len(), header.len());
        assert_eq!(
            record[fs].parse::<f64>().unwrap(),
            expected.as_f64().unwrap()
        );
    }
    // Frequencies with a reference: deviations per mode; numbers plain where short.
    let body = json!({"reference": true, "speed_ratios": [1, 5], "num_frequencies": 2});
    let (_, _, text) = s.post_accept("/v1/frequencies", "text/csv", &body).await;
    let (_, json_body) = s.post("/v1/frequencies", &body).await;
    assert!(
        !text.contains("e0"),
        "scientific where plain is short: {text}"
    );
    let (header, records) = read_csv(&text);
    let dev = column(&header, "deviation_2 [-]");
    let pim = &json_body["tables"][2]["rows"][1];
    let line = records
        .iter()
        .filter(|r| r[0] == "pim")
        .nth(1)
        .expect("a pim line per speed");
    assert_eq!(
        line[dev].parse::<f64>().unwrap(),
        pim["deviations"][1].as_f64().unwrap()
    );
    assert_eq!(records.iter().filter(|r| r[0] == "reference").count(), 2);
    // The coupled model: mode types and axial fractions.
    let body = json!({"coupling": "axial_bending", "angular_speeds": [0, 10],
                      "methods": [{"method": "fem", "elements": 6}], "num_frequencies": 3});
    let (_, _, text) = s.post_accept("/v1/frequencies", "text/csv", &body).await;
    let (_, json_body) = s.post("/v1/frequencies", &body).await;
    let (header, records) = read_csv(&text);
    let types = column(&header, "mode_type_3 [axial|bending]");
    assert_eq!(
        json!(records[1][types]),
        json_body["tables"][0]["rows"][1]["mode_types"][2]
    );
    // Campbell crossings as a CSV of their own.
    let body = json!({"excitation_orders": [1, 2], "bending": "flapwise",
                      "methods": [{"method": "fem", "elements": 6}]});
    let r = s
        .client
        .post(s.url("/v1/campbell?table=crossings"))
        .header("accept", "text/csv")
        .json(&body)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 200);
    let (header, records) = read_csv(&r.text().await.unwrap());
    let (_, json_body) = s.post("/v1/campbell", &body).await;
    let crossings: Vec<&Value> = json_body["excitation"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|e| e["crossings"].as_array().unwrap())
        .collect();
    assert!(!crossings.is_empty());
    assert_eq!(records.len(), crossings.len());
    let g = column(&header, "speed_ratio [-]");
    for (record, c) in records.iter().zip(crossings) {
        assert_eq!(
            record[g].parse::<f64>().unwrap(),
            c["speed_ratio"].as_f64().unwrap()
        );
    }
}

#[test]
fn the_cli_prints_physical_units_beside_the_dimensionless_ones() {
    use std::io::Write;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_spinmodes"))
        .args(["solve", "-"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(br#"{"angular_speeds": [0, 10], "num_frequencies": 2}"#)
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("ω1 rad/s") && text.contains("f1 Hz"),
        "{text}"
    );
    // The first mode at rest of the paper's beam: ω̄ = 3.516 sqrt(ν), f = ω̄ / (2π T).
    let line = text.lines().find(|l| l.contains("0.0000")).unwrap();
    let hz: f64 = line.split_whitespace().nth(5).unwrap().parse().unwrap();
    let omega_bar: f64 = line.split_whitespace().nth(3).unwrap().parse().unwrap();
    let t = 0.851_5;
    assert!(
        (hz - omega_bar / (std::f64::consts::TAU * t)).abs() < 1e-3 * hz,
        "{line}"
    );
}

/// Issue 25 item 5: an answer lists the units of the fields it carries (a dimensionless one no
/// `rpm`, `frequencies_hz`, `time_scale`), and an unknown field's error names the fields the
/// endpoint takes (on `/v1/frequencies`, not `polynomials`, `excitation_orders` or
/// `gradient_indices`, which it refuses).
#[tokio::test]
async fn answers_and_errors_name_only_what_the_endpoint_has() {
    let s = Server::start().await;
    let (_, dimensionless) = s
        .post(
            "/v1/frequencies",
            &json!({"dimensionless": {"nu": 1}, "speed_ratios": [1]}),
        )
        .await;
    let units = dimensionless["units"].as_object().unwrap();
    for absent in [
        "angular_speed",
        "rpm",
        "frequencies_rad_s",
        "frequencies_hz",
        "time_scale",
    ] {
        assert!(!units.contains_key(absent), "{absent}: {units:?}");
        assert!(dimensionless["tables"][0]["rows"][0].get(absent).is_none());
    }
    let (_, physical) = s.post("/v1/frequencies", &json!({"rpm": [10]})).await;
    for present in ["rpm", "frequencies_hz", "time_scale"] {
        assert!(physical["units"].get(present).is_some(), "{present}");
    }
    let (status, problem) = s
        .post("/v1/frequencies", &json!({"polynomial": true}))
        .await;
    assert_eq!(status, 422, "{problem}");
    let detail = problem["detail"].as_str().unwrap();
    assert!(
        detail.contains("unknown field `polynomial`") && detail.contains("`reference`"),
        "{detail}"
    );
    for refused in [
        "polynomials",
        "excitation_orders",
        "gradient_indices",
        "axes",
    ] {
        assert!(
            !detail.contains(&format!("`{refused}`")),
            "{refused}: {detail}"
        );
    }
    let (_, problem) = s
        .post("/v1/mode-shapes", &json!({"polynomial": true}))
        .await;
    let detail = problem["detail"].as_str().unwrap();
    assert!(
        detail.contains("`polynomials`") && !detail.contains("`reference`"),
        "{detail}"
    );
}

/// Issue 25 item 5: `docs/figures/` holds a render of every README example that writes an SVG
/// and nothing else (`docs/figures/render.sh` runs those very commands), so the README's claim
/// that its examples are rendered there stays true.
#[test]
fn docs_figures_are_the_readmes_examples() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = include_str!("../../README.md");
    let mut examples: Vec<String> = readme
        .split("-o ")
        .skip(1)
        .filter_map(|rest| rest.split_whitespace().next())
        .filter_map(|file| file.strip_suffix(".svg"))
        .map(str::to_string)
        .collect();
    examples.sort();
    examples.dedup();
    assert!(examples.len() >= 5, "{examples:?}");
    let mut rendered: Vec<String> = std::fs::read_dir(root.join("docs/figures"))
        .unwrap()
        .filter_map(|e| {
            let name = e.unwrap().file_name().to_string_lossy().to_string();
            name.strip_suffix(".png").map(str::to_string)
        })
        .collect();
    rendered.sort();
    assert_eq!(
        rendered, examples,
        "docs/figures/*.png against the README's -o NAME.svg"
    );
    for name in &examples {
        assert!(
            root.join(format!("docs/figures/{name}.svg")).exists(),
            "{name}.svg"
        );
    }
}

#[tokio::test]
async fn every_route_is_in_the_spec_and_answers_it() {
    let s = Server::start().await;
    let spec = spec();
    let paths: Vec<&String> = spec["paths"].as_object().unwrap().keys().collect();
    let expected = [
        "/",
        "/v1/frequencies",
        "/v1/batch",
        "/v1/campbell",
        "/v1/sweeps/gradient-index",
        "/v1/sweeps/slenderness",
        "/v1/mode-shapes",
        "/v1/transient",
        "/v1/import/elastodyn",
        "/v1/import/elastodyn-tower",
        "/v1/import/bmodes",
        "/v1/methods",
        "/healthz",
        "/metrics",
        "/openapi.yaml",
    ];
    assert_eq!(paths.len(), expected.len());
    for p in expected {
        assert!(spec["paths"].get(p).is_some(), "{p} not in openapi.yaml");
    }
    let methods: Value = s.get_json("/v1/methods").await;
    assert_conforms("MethodsResponse", &methods);
    assert_eq!(methods["limits"]["max_elements"], 10_000);
    let health: Value = s.get_json("/healthz").await;
    assert_eq!(health["status"], "ok");
    let page = s.client.get(s.url("/")).send().await.unwrap();
    assert_eq!(page.headers()["content-type"], "text/html; charset=utf-8");
    assert_eq!(page.text().await.unwrap(), spinmodes::api::PAGE_HTML);
    let yaml = s.client.get(s.url("/openapi.yaml")).send().await.unwrap();
    assert_eq!(yaml.headers()["content-type"], "application/yaml");
    assert_eq!(
        yaml.text().await.unwrap(),
        std::fs::read_to_string("openapi.yaml").unwrap()
    );
    // The spec's limits are the server's limits.
    let spec_elements =
        &spec["components"]["schemas"]["Method"]["oneOf"][1]["properties"]["elements"]["maximum"];
    assert_eq!(spec_elements, &methods["limits"]["max_elements"]);
    let spec_nodes =
        &spec["components"]["schemas"]["Method"]["oneOf"][2]["properties"]["nodes"]["maximum"];
    assert_eq!(spec_nodes, &methods["limits"]["max_nodes"]);
    let spec_speeds = &spec["components"]["schemas"]["SpeedList"]["maxItems"];
    assert_eq!(spec_speeds, &methods["limits"]["max_speeds"]);
}

/// The file readers' bounds (`spinmodes::import::MAX_STATIONS`, `MAX_BLADES`) are the ones
/// `openapi.yaml` states for the tower import.
#[test]
fn the_import_bounds_are_the_ones_the_spec_states() {
    let spec = spec();
    let text = spec["paths"]["/v1/import/elastodyn-tower"]["post"]["description"]
        .as_str()
        .unwrap()
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    let thousands = |n: usize| {
        let s = n.to_string();
        let (head, tail) = s.split_at(s.len() - 3);
        format!("{head},{tail}")
    };
    for stated in [
        format!(
            "outside 2 to {} stations",
            thousands(spinmodes::import::MAX_STATIONS)
        ),
        format!("NumBl outside 1 to {}", spinmodes::import::MAX_BLADES),
    ] {
        assert!(text.contains(&stated), "{stated:?} not in {text:?}");
    }
}
