//! The files of `vtol linearize`: `A.csv`, `B.csv`, `C.csv`, `D.csv` (first row the column
//! variables, first column the row variables), `eigenvalues.csv` (one row per mode), and
//! `linearization.json` (names, matrices, operating point, eigenvalues and modes). Numbers are
//! the shortest text that reads back to the same double, as in `results.csv`; every file is
//! written atomically.

use std::io::Write;
use std::path::{Path, PathBuf};

use nalgebra::DMatrix;
use serde_json::json;

use super::{Linearization, Mode};
use crate::error::{Error, Result};
use crate::recording::write_atomic;

/// Write all files into `dir` (created if needed); returns their paths.
pub fn write_all(lin: &Linearization, dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let m = &lin.model;
    let mut written = Vec::new();
    for (file, matrix, rows, cols) in [
        ("A.csv", &m.a, &lin.states, &lin.states),
        ("B.csv", &m.b, &lin.states, &lin.inputs),
        ("C.csv", &m.c, &lin.outputs, &lin.states),
        ("D.csv", &m.d, &lin.outputs, &lin.inputs),
    ] {
        let path = dir.join(file);
        let corner = &file[..1];
        write_atomic(&path, |w| matrix_csv(w, corner, matrix, rows, cols))?;
        written.push(path);
    }
    let path = dir.join("eigenvalues.csv");
    write_atomic(&path, |w| modes_csv(w, &lin.modes))?;
    written.push(path);
    let path = dir.join("modes.md");
    write_atomic(&path, |w| w.write_all(markdown(lin).as_bytes()))?;
    written.push(path);
    let path = dir.join("linearization.json");
    let text = serde_json::to_string_pretty(&to_json(lin))
        .map_err(|e| Error::Config(format!("linearization.json: {e}")))?;
    write_atomic(&path, |w| w.write_all(text.as_bytes()))?;
    written.push(path);
    Ok(written)
}

/// A matrix as CSV with its row and column names.
pub fn matrix_csv(
    w: &mut impl Write,
    corner: &str,
    matrix: &DMatrix<f64>,
    rows: &[String],
    cols: &[String],
) -> std::io::Result<()> {
    field(w, corner)?;
    for c in cols {
        w.write_all(b",")?;
        field(w, c)?;
    }
    w.write_all(b"\n")?;
    let mut num = zmij::Buffer::new();
    for (i, r) in rows.iter().enumerate() {
        field(w, r)?;
        for j in 0..cols.len() {
            w.write_all(b",")?;
            w.write_all(num.format(matrix[(i, j)]).as_bytes())?;
        }
        w.write_all(b"\n")?;
    }
    Ok(())
}

fn field(w: &mut impl Write, s: &str) -> std::io::Result<()> {
    if s.contains([',', '"', '\n', '\r']) {
        write!(w, "\"{}\"", s.replace('"', "\"\""))
    } else {
        w.write_all(s.as_bytes())
    }
}

/// The header of `eigenvalues.csv`.
pub const MODES_HEADER: &str = "mode,real,imag,pair,natural_frequency_rad_s,natural_frequency_hz,\
damping,time_constant_s,period_s,dominant_states";

fn modes_csv(w: &mut impl Write, modes: &[Mode]) -> std::io::Result<()> {
    writeln!(w, "{MODES_HEADER}")?;
    let mut num = zmij::Buffer::new();
    for m in modes {
        let e = &m.eigen;
        let mut cells = vec![m.kind.to_string()];
        cells.push(num.format(e.value.re).to_owned());
        cells.push(num.format(e.value.im).to_owned());
        cells.push(m.pair.to_string());
        let wn = e.natural_frequency();
        cells.push(num.format(wn).to_owned());
        cells.push(num.format(wn / std::f64::consts::TAU).to_owned());
        cells.push(num.format(e.damping()).to_owned());
        let opt = |x: Option<f64>, num: &mut zmij::Buffer| {
            x.map(|x| num.format(x).to_owned()).unwrap_or_default()
        };
        cells.push(opt(e.time_constant(), &mut num));
        cells.push(opt(e.period(), &mut num));
        cells.push(dominant_text(m));
        for (i, c) in cells.iter().enumerate() {
            if i > 0 {
                w.write_all(b",")?;
            }
            field(w, c)?;
        }
        w.write_all(b"\n")?;
    }
    Ok(())
}

/// `name 1.00; name 0.45` — the dominant states of a mode.
fn dominant_text(m: &Mode) -> String {
    m.dominant
        .iter()
        .map(|(n, x)| format!("{n} {x:.2}"))
        .collect::<Vec<_>>()
        .join("; ")
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

/// Non-finite numbers as null (JSON has no NaN).
fn finite(x: f64) -> serde_json::Value {
    if x.is_finite() {
        json!(x)
    } else {
        serde_json::Value::Null
    }
}

/// The content of `linearization.json`.
pub fn to_json(lin: &Linearization) -> serde_json::Value {
    let named = |names: &[String], values: &[f64]| -> serde_json::Value {
        names
            .iter()
            .zip(values)
            .map(|(n, x)| (n.clone(), finite(*x)))
            .collect::<serde_json::Map<_, _>>()
            .into()
    };
    let modes: Vec<serde_json::Value> = lin.modes.iter().map(mode_json).collect();
    json!({
        "format": "vtol-fmu/linearization",
        "target": lin.target.display().to_string(),
        "name": lin.name,
        "operating_point": {
            "at": lin.point,
            "start_values": lin.start_values.iter()
                .map(|(n, v)| json!([n, v.to_text()])).collect::<Vec<_>>(),
            "states": named(&lin.states, &lin.state_values),
            "inputs": named(&lin.inputs, &lin.input_values),
            "outputs": named(&lin.outputs, &lin.output_values),
        },
        "states": lin.states,
        "inputs": lin.inputs,
        "outputs": lin.outputs,
        "A": rows(&lin.model.a),
        "B": rows(&lin.model.b),
        "C": rows(&lin.model.c),
        "D": rows(&lin.model.d),
        "eigenvalues": lin.eigen.iter().map(|e| json!([e.value.re, e.value.im])).collect::<Vec<_>>(),
        "modes": modes,
    })
}

fn mode_json(m: &Mode) -> serde_json::Value {
    let e = &m.eigen;
    let wn = e.natural_frequency();
    json!({
        "name": m.kind.to_string(),
        "eigenvalue": [e.value.re, e.value.im],
        "pair": m.pair,
        "natural_frequency_rad_s": wn,
        "natural_frequency_hz": wn / std::f64::consts::TAU,
        "damping": finite(e.damping()),
        "time_constant_s": e.time_constant(),
        "period_s": e.period(),
        "dominant_states": m.dominant.iter().map(|(n, x)| json!([n, x])).collect::<Vec<_>>(),
        "eigenvector": e.vector.iter().map(|c| json!([c.re, c.im])).collect::<Vec<_>>(),
    })
}

/// The printed table: one line per mode.
/// The modes as a Markdown table (`DIR/modes.md`), one row per real eigenvalue or conjugate
/// pair, for a report: the form `examples/results.md` quotes.
pub fn markdown(lin: &Linearization) -> String {
    let mut s = format!(
        "`{}` at `{}`: {} states, {} inputs, {} outputs.\n\n\
         | mode | eigenvalue (1/s) | ωn (rad/s) | ζ | τ or period (s) | dominant states |\n\
         |---|---|---|---|---|---|\n",
        lin.name,
        lin.point,
        lin.states.len(),
        lin.inputs.len(),
        lin.outputs.len()
    );
    for m in &lin.modes {
        let e = &m.eigen;
        let value = if m.pair {
            format!("{:.4} ± {:.4}i", e.value.re, e.value.im)
        } else {
            format!("{:.4}", e.value.re)
        };
        let zeta = if e.damping().is_finite() {
            format!("{:.3}", e.damping())
        } else {
            "–".into()
        };
        let time = match (e.time_constant(), e.period()) {
            (Some(tau), _) => format!("τ {tau:.3}"),
            (None, Some(period)) => format!("T {period:.3}"),
            (None, None) => "–".into(),
        };
        s.push_str(&format!(
            "| {} | {value} | {:.4} | {zeta} | {time} | {} |\n",
            m.kind,
            e.natural_frequency(),
            dominant_text(m)
        ));
    }
    s
}

pub fn table(lin: &Linearization) -> String {
    let mut s = format!(
        "{:<28} {:>24} {:>10} {:>9} {:>7} {:>10} {:>10}  dominant states\n",
        "mode", "eigenvalue (1/s)", "ωn rad/s", "ωn Hz", "ζ", "τ s", "period s"
    );
    for m in &lin.modes {
        let e = &m.eigen;
        let value = if m.pair {
            format!("{:.4} ± {:.4}i", e.value.re, e.value.im)
        } else {
            format!("{:.4}", e.value.re)
        };
        let wn = e.natural_frequency();
        let opt = |x: Option<f64>| x.map(|x| format!("{x:.3}")).unwrap_or_else(|| "–".into());
        let zeta = if e.damping().is_finite() {
            format!("{:.3}", e.damping())
        } else {
            "–".into()
        };
        s.push_str(&format!(
            "{:<28} {:>24} {:>10.4} {:>9.4} {:>7} {:>10} {:>10}  {}\n",
            m.kind.to_string(),
            value,
            wn,
            wn / std::f64::consts::TAU,
            zeta,
            opt(e.time_constant()),
            opt(e.period()),
            dominant_text(m)
        ));
    }
    s
}
