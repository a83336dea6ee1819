//! A loaded system: the SSD, its FMUs imported, and the wiring tables the stepping loop uses.
//!
//! Everything that needs names, hashing or allocation happens here, once: connections become
//! arrays of value references and signal indices, so the loop in [`crate::master`] only copies
//! numbers and calls the FMUs.
//!
//! FMU sources resolve as follows. In a `.ssp`, `source` names a member of the archive,
//! relative to its root, read in place (no unpacked copy). For an unpacked `.ssd`, a
//! `resources/<file>` source is looked up, in order, in `$VTOL_FMU_DIR/<file>`, next to the
//! `.ssd` (`<dir>/resources/<file>`), `$CARGO_TARGET_DIR/fmu/<file>`, and `target/fmu/<file>`
//! in the `.ssd`'s directory and each ancestor — the workspace's `cargo xtask fmus` output
//! (ARCHITECTURE.md §8). Other relative sources resolve against the `.ssd`'s directory;
//! absolute paths and `file:` URIs are used as given.

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::fmu::{Causality, Fmu, VarType};
use crate::order::gauss_seidel_order;
use crate::ssd::{ConnectorKind, SystemStructure};
use crate::value::Value;

/// Environment variable naming the directory that holds `<id>.fmu` files.
pub const FMU_DIR_ENV: &str = "VTOL_FMU_DIR";

/// A system ready to be simulated any number of times.
#[derive(Debug)]
pub struct System {
    /// The `.ssd` or `.ssp` it was loaded from.
    pub file: PathBuf,
    /// The parsed description.
    pub structure: SystemStructure,
    pub(crate) fmus: Vec<Fmu>,
    pub(crate) components: Vec<ComponentPlan>,
    /// Names of all signals (every output of every component), `<component>.<variable>`.
    pub(crate) signal_names: Vec<String>,
    /// Gauss-Seidel order (component indices).
    pub(crate) order: Vec<usize>,
}

/// Precomputed tables for one component.
#[derive(Debug, Clone)]
pub(crate) struct ComponentPlan {
    pub name: String,
    pub fmu: usize,
    /// First signal index of this component's outputs: Reals, then Integers, then Booleans.
    pub signal_offset: usize,
    pub out_real_vrs: Vec<u32>,
    pub out_int_vrs: Vec<u32>,
    pub out_bool_vrs: Vec<u32>,
    /// Connected inputs by type: value references and the signal index that drives each.
    pub in_real_vrs: Vec<u32>,
    pub in_real_src: Vec<usize>,
    pub in_int_vrs: Vec<u32>,
    pub in_int_src: Vec<usize>,
    pub in_bool_vrs: Vec<u32>,
    pub in_bool_src: Vec<usize>,
    /// SSD parameter bindings, validated against the FMU (variable index, value).
    pub bindings: Vec<(usize, Value)>,
    pub feedthrough: bool,
}

impl System {
    /// Load a `.ssd` or `.ssp` file and import its FMUs.
    pub fn load(path: impl AsRef<Path>) -> Result<System> {
        let path = path.as_ref();
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("ssp") => {
                // Members are read straight from the archive: the FMUs are unpacked once, by
                // the importer, instead of once here and once there.
                let file = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
                let zip = zip::ZipArchive::new(std::io::BufReader::new(file))
                    .map_err(|e| Error::ssd(path, format!("not a valid SSP (zip) archive: {e}")))?;
                let zip = std::cell::RefCell::new(zip);
                let read = |name: &str| -> std::result::Result<Vec<u8>, String> {
                    let name = name.trim_start_matches("./");
                    let mut zip = zip.borrow_mut();
                    let mut member = zip
                        .by_name(name)
                        .map_err(|_| format!("'{name}' is not in the archive"))?;
                    let mut buf = Vec::with_capacity(member.size() as usize);
                    std::io::Read::read_to_end(&mut member, &mut buf)
                        .map_err(|e| format!("cannot read '{name}' from the archive: {e}"))?;
                    Ok(buf)
                };
                let xml = read("SystemStructure.ssd")
                    .and_then(|b| String::from_utf8(b).map_err(|_| "not UTF-8".into()))
                    .map_err(|m| Error::ssd(path, format!("SystemStructure.ssd: {m}")))?;
                let shown = PathBuf::from(format!("{}!/SystemStructure.ssd", path.display()));
                let structure = crate::ssd::parse_ssd_with(&xml, &shown, &|src| {
                    read(src).and_then(|b| String::from_utf8(b).map_err(|_| "not UTF-8".into()))
                })?;
                Self::build(path, structure, |source| {
                    let bytes = read(source)?;
                    let shown = PathBuf::from(format!("{}!/{source}", path.display()));
                    Ok((source.to_owned(), FmuFile::Bytes(bytes, shown)))
                })
            }
            Some("ssd") | Some("xml") => {
                let structure = SystemStructure::from_file(path)?;
                let ssd_dir = path
                    .parent()
                    .map(Path::to_path_buf)
                    .unwrap_or_else(|| PathBuf::from("."));
                Self::build(path, structure, |source| {
                    let p = resolve_source(&ssd_dir, source)?;
                    let key = std::fs::canonicalize(&p)
                        .unwrap_or_else(|_| p.clone())
                        .display()
                        .to_string();
                    Ok((key, FmuFile::Path(p)))
                })
            }
            _ => Err(Error::Config(format!(
                "{}: expected a .ssd or .ssp system",
                path.display()
            ))),
        }
    }

    /// Import the FMUs and build the tables. `resolve` maps a component `source` to a key
    /// (components with equal keys share one import; instances stay independent) and the file.
    fn build(
        file: &Path,
        structure: SystemStructure,
        resolve: impl Fn(&str) -> std::result::Result<(String, FmuFile), String>,
    ) -> Result<System> {
        let err = |m: String| Error::ssd(file, m);
        let mut fmus: Vec<Fmu> = Vec::new();
        let mut keys: Vec<String> = Vec::new();
        let mut fmu_of = Vec::with_capacity(structure.components.len());
        for c in &structure.components {
            let cel = format!(
                "<ssd:Component name=\"{}\" source=\"{}\">",
                c.name, c.source
            );
            let (key, fmu_file) = resolve(&c.source).map_err(|m| err(format!("{cel}: {m}")))?;
            let idx = match keys.iter().position(|k| *k == key) {
                Some(i) => i,
                None => {
                    let fmu = match fmu_file {
                        FmuFile::Path(p) => Fmu::load(&p)?,
                        FmuFile::Bytes(b, shown) => Fmu::from_bytes(b, &shown)?,
                    };
                    if !fmu.has_co_simulation {
                        return Err(err(format!(
                            "{cel}: {} has no Co-Simulation interface",
                            fmu.path.display()
                        )));
                    }
                    fmus.push(fmu);
                    keys.push(key);
                    fmus.len() - 1
                }
            };
            fmu_of.push(idx);
        }

        // Outputs and signal layout.
        let mut components = Vec::with_capacity(structure.components.len());
        let mut signal_names = Vec::new();
        for (ci, c) in structure.components.iter().enumerate() {
            let fmu = &fmus[fmu_of[ci]];
            let cel = format!("<ssd:Component name=\"{}\">", c.name);
            // Declared connectors must exist in the FMU with a matching causality and type.
            for k in &c.connectors {
                let v = fmu.variable(&k.name).ok_or_else(|| {
                    err(format!(
                        "{cel}: connector '{}' is not a variable of {}",
                        k.name,
                        fmu.path.display()
                    ))
                })?;
                let ok = matches!(
                    (k.kind, v.causality),
                    (ConnectorKind::Input, Causality::Input)
                        | (ConnectorKind::Output, Causality::Output)
                        | (ConnectorKind::Parameter, Causality::Parameter)
                        | (
                            ConnectorKind::CalculatedParameter,
                            Causality::CalculatedParameter
                        )
                );
                if !ok {
                    return Err(err(format!(
                        "{cel}: connector '{}' is declared {} but the FMU variable is {}",
                        k.name,
                        k.kind.as_str(),
                        v.causality.as_str()
                    )));
                }
                // SSP 1.0: a connector type that differs from the FMU variable's is an error.
                if let Some(ty) = k.ty
                    && ty != v.ty
                {
                    return Err(err(format!(
                        "{cel}: connector '{}' is declared <ssc:{ty:?}> but the FMU variable \
                         is {:?} in {}",
                        k.name,
                        v.ty,
                        fmu.path.display()
                    )));
                }
            }
            let mut plan = ComponentPlan {
                name: c.name.clone(),
                fmu: fmu_of[ci],
                signal_offset: signal_names.len(),
                out_real_vrs: Vec::new(),
                out_int_vrs: Vec::new(),
                out_bool_vrs: Vec::new(),
                in_real_vrs: Vec::new(),
                in_real_src: Vec::new(),
                in_int_vrs: Vec::new(),
                in_int_src: Vec::new(),
                in_bool_vrs: Vec::new(),
                in_bool_src: Vec::new(),
                bindings: Vec::new(),
                feedthrough: false,
            };
            for ty in [VarType::Real, VarType::Integer, VarType::Boolean] {
                for oi in fmu.outputs() {
                    let v = &fmu.variables[oi];
                    if v.ty != ty {
                        continue;
                    }
                    signal_names.push(format!("{}.{}", c.name, v.name));
                    match ty {
                        VarType::Real => plan.out_real_vrs.push(v.value_reference),
                        VarType::Integer => plan.out_int_vrs.push(v.value_reference),
                        _ => plan.out_bool_vrs.push(v.value_reference),
                    }
                }
            }
            for p in &c.parameters {
                let vi = fmu.index_of(&p.name).ok_or_else(|| {
                    err(format!(
                        "{cel}: parameter binding '{}': no such variable in {}",
                        p.name,
                        fmu.path.display()
                    ))
                })?;
                plan.bindings.push((vi, p.value.clone()));
            }
            components.push(plan);
        }

        // Connections → per-input source signal.
        let comp_index = |name: &str| structure.components.iter().position(|c| c.name == name);
        let mut edges = Vec::new();
        let mut connected_inputs: Vec<Vec<usize>> = vec![Vec::new(); components.len()];
        let mut connected_outputs: Vec<Vec<usize>> = vec![Vec::new(); components.len()];
        for conn in &structure.connections {
            let cel = format!(
                "<ssd:Connection {}.{} -> {}.{}>",
                conn.start_element, conn.start_connector, conn.end_element, conn.end_connector
            );
            let si = comp_index(&conn.start_element).expect("checked by the parser");
            let ei = comp_index(&conn.end_element).expect("checked by the parser");
            let sf = &fmus[components[si].fmu];
            let ef = &fmus[components[ei].fmu];
            let sv = sf.variable(&conn.start_connector).expect("checked above");
            let evi = ef.index_of(&conn.end_connector).expect("checked above");
            let ev = &ef.variables[evi];
            let sname = format!("{}.{}", conn.start_element, conn.start_connector);
            let signal = signal_names
                .iter()
                .position(|n| *n == sname)
                .ok_or_else(|| {
                    err(format!(
                        "{cel}: '{}' is a {:?} output, which cannot be connected",
                        sname, sv.ty
                    ))
                })?;
            let plan = &mut components[ei];
            match (sv.ty, ev.ty) {
                (VarType::Real | VarType::Integer, VarType::Real) => {
                    plan.in_real_vrs.push(ev.value_reference);
                    plan.in_real_src.push(signal);
                }
                (VarType::Integer, VarType::Integer) => {
                    plan.in_int_vrs.push(ev.value_reference);
                    plan.in_int_src.push(signal);
                }
                (VarType::Boolean, VarType::Boolean) => {
                    plan.in_bool_vrs.push(ev.value_reference);
                    plan.in_bool_src.push(signal);
                }
                (a, b) => {
                    return Err(err(format!(
                        "{cel}: cannot connect a {a:?} output to a {b:?} input"
                    )));
                }
            }
            connected_inputs[ei].push(evi);
            connected_outputs[si].push(sf.index_of(&conn.start_connector).expect("checked above"));
            edges.push((si, ei));
        }
        // Only feedthrough from a connected input to a connected output can close a loop
        // (the dynamics' specific_force depends on its inputs but drives nothing).
        for (ci, plan) in components.iter_mut().enumerate() {
            plan.feedthrough =
                fmus[plan.fmu].any_feedthrough(&connected_outputs[ci], &connected_inputs[ci]);
        }
        let feedthrough: Vec<bool> = components.iter().map(|c| c.feedthrough).collect();
        let order = gauss_seidel_order(components.len(), &edges, &feedthrough);

        Ok(System {
            file: file.to_path_buf(),
            structure,
            fmus,
            components,
            signal_names,
            order,
        })
    }

    /// The system's name: the SSD's `name`, else the file stem.
    pub fn name(&self) -> String {
        if !self.structure.name.is_empty() {
            return self.structure.name.clone();
        }
        self.file
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "system".into())
    }

    /// Names of all recorded signals, `<component>.<variable>`.
    pub fn signal_names(&self) -> &[String] {
        &self.signal_names
    }

    /// Component names in Gauss-Seidel order.
    pub fn gauss_seidel_order(&self) -> Vec<&str> {
        self.order
            .iter()
            .map(|&i| self.components[i].name.as_str())
            .collect()
    }

    /// The FMU behind component `name`.
    pub fn fmu_of(&self, component: &str) -> Option<&Fmu> {
        self.components
            .iter()
            .find(|c| c.name == component)
            .map(|c| &self.fmus[c.fmu])
    }

    /// The value a component's SSD bindings give variable `variable`, if any.
    pub fn binding(&self, component: &str, variable: &str) -> Option<&Value> {
        self.structure
            .component(component)?
            .parameters
            .iter()
            .rev()
            .find(|p| p.name == variable)
            .map(|p| &p.value)
    }
}

/// Where an FMU comes from: a file, or a member of a `.ssp` already read into memory.
enum FmuFile {
    Path(PathBuf),
    Bytes(Vec<u8>, PathBuf),
}

/// Find the FMU file for `source` of a component of an unpacked `.ssd` in `ssd_dir`.
pub fn resolve_source(ssd_dir: &Path, source: &str) -> std::result::Result<PathBuf, String> {
    if source.starts_with("file:") {
        let url = url::Url::parse(source).map_err(|e| format!("bad URI: {e}"))?;
        let p = url
            .to_file_path()
            .map_err(|_| "not a local file URI".to_string())?;
        return if p.is_file() {
            Ok(p)
        } else {
            Err(format!("{} not found", p.display()))
        };
    }
    let src = Path::new(source);
    if src.is_absolute() {
        return if src.is_file() {
            Ok(src.to_path_buf())
        } else {
            Err(format!("{source} not found"))
        };
    }
    let mut tried = Vec::new();
    let rest = source.strip_prefix("resources/");
    let mut try_path = |p: PathBuf| -> Option<PathBuf> {
        if p.is_file() {
            Some(p)
        } else {
            tried.push(p.display().to_string());
            None
        }
    };
    if let Some(rest) = rest
        && let Some(dir) = std::env::var_os(FMU_DIR_ENV)
        && let Some(p) = try_path(PathBuf::from(dir).join(rest))
    {
        return Ok(p);
    }
    if let Some(p) = try_path(ssd_dir.join(src)) {
        return Ok(p);
    }
    if let Some(rest) = rest {
        if let Some(dir) = std::env::var_os("CARGO_TARGET_DIR")
            && let Some(p) = try_path(PathBuf::from(dir).join("fmu").join(rest))
        {
            return Ok(p);
        }
        let start = std::fs::canonicalize(ssd_dir).unwrap_or_else(|_| ssd_dir.to_path_buf());
        for dir in start.ancestors() {
            if let Some(p) = try_path(dir.join("target").join("fmu").join(rest)) {
                return Ok(p);
            }
        }
    }
    Err(format!(
        "FMU not found (looked in {}); build the FMUs with `cargo xtask fmus` or set {FMU_DIR_ENV}",
        tried.join(", ")
    ))
}
