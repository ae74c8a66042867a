//! The one-way order of the model crate's modules (its `lib.rs` top doc): `lib.rs` declares
//! them in layers (each run of `pub mod` lines is one), and a module may use only modules of
//! earlier layers, so that data flows one way and no two modules form a circle. Read from the
//! files themselves: every `crate::name` outside a comment is an arrow.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The top-level modules and their layers, in the order `lib.rs` declares them: a layer is a
/// run of consecutive `pub mod` lines.
fn declared_layers(src: &Path) -> Vec<(String, usize)> {
    let mut layer = 0;
    let mut in_run = false;
    let mut out = Vec::new();
    for line in std::fs::read_to_string(src.join("lib.rs")).unwrap().lines() {
        match line.strip_prefix("pub mod ") {
            Some(name) => {
                in_run = true;
                out.push((name.trim_end_matches(';').to_string(), layer));
            }
            None if in_run => {
                in_run = false;
                layer += 1;
            }
            None => {}
        }
    }
    out
}

/// The modules a file's code names as `crate::name` or in `use crate::{name, …}`.
fn arrows(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for line in text.lines() {
        let code = line.trim_start();
        if code.starts_with("//") {
            continue;
        }
        let code = code.split(" //").next().unwrap_or("");
        for (i, _) in code.match_indices("crate::") {
            let rest = &code[i + "crate::".len()..];
            let names: Vec<&str> = match rest.strip_prefix('{') {
                Some(group) => group
                    .split([',', '}'])
                    .map(|n| n.trim().split("::").next().unwrap_or(""))
                    .collect(),
                None => vec![rest],
            };
            for name in names {
                let name: String = name
                    .chars()
                    .take_while(|c| c.is_ascii_lowercase() || *c == '_' || c.is_ascii_digit())
                    .collect();
                if !name.is_empty() {
                    out.insert(name);
                }
            }
        }
    }
    out
}

#[test]
fn every_module_uses_only_the_layers_before_its_own() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let layers = declared_layers(&src);
    let layer_of = |name: &str| layers.iter().find(|(m, _)| m == name).map(|&(_, l)| l);
    assert!(
        layers.len() > 15 && layers.last().unwrap().1 > 5,
        "{layers:?}"
    );
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut breaking = Vec::new();
    for path in &files {
        let rel = path.strip_prefix(&src).unwrap();
        let module = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        if module == "lib" {
            continue;
        }
        let own = layer_of(&module)
            .unwrap_or_else(|| panic!("{} is not declared in lib.rs", rel.display()));
        for name in arrows(&std::fs::read_to_string(path).unwrap()) {
            if name == module {
                continue;
            }
            if let Some(at) = layer_of(&name)
                && at >= own
            {
                breaking.push(format!("{} -> {name}", rel.display()));
            }
        }
    }
    assert!(
        breaking.is_empty(),
        "arrows to the module's own layer or a later one: {breaking:#?}"
    );
}

/// The reader itself: it sees the arrows of `use` groups and paths, and none in comments.
#[test]
fn the_arrow_reader_sees_paths_and_groups() {
    let text = "use crate::{basis::Basis, error::ModelError};\n\
                // crate::study is only named here\n\
                let x = crate::solve::stations(3); // crate::cache\n";
    let found: Vec<String> = arrows(text).into_iter().collect();
    assert_eq!(found, ["basis", "error", "solve"]);
}
