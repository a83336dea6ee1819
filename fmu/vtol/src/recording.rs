//! Recorded signals, held in memory and written as `results.csv` (ARCHITECTURE.md §6.3).
//!
//! Rows are stored row-major in one `Vec<f64>` because the master appends a whole row per
//! communication point with a single `extend_from_slice` (no per-column work in the loop);
//! columns are gathered on demand for metrics, plots and tests.

use std::io::Write;
use std::path::Path;

use crate::error::{Error, Result};

/// Time plus named signals, one row per recorded communication point.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    names: Vec<String>,
    time: Vec<f64>,
    values: Vec<f64>,
}

impl Recording {
    /// An empty recording with the given column names (without `time`).
    pub fn new(names: Vec<String>) -> Self {
        Recording {
            names,
            time: Vec::new(),
            values: Vec::new(),
        }
    }

    /// Reserve room for `rows` more rows, so that recording does not reallocate in the loop.
    pub fn reserve(&mut self, rows: usize) {
        self.time.reserve(rows);
        self.values.reserve(rows * self.names.len());
    }

    /// Append one row. `row.len()` must equal the number of columns.
    #[inline]
    pub fn push(&mut self, time: f64, row: &[f64]) {
        debug_assert_eq!(row.len(), self.names.len());
        self.time.push(time);
        self.values.extend_from_slice(row);
    }

    /// Column names (without `time`), `<component>.<variable>` for a system.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether no row was recorded.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// The time column.
    pub fn time(&self) -> &[f64] {
        &self.time
    }

    /// Index of the column called `name`.
    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The column called `name` (`"time"` gives the time column).
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        if name == "time" {
            return Some(self.time.clone());
        }
        self.column_index(name).map(|c| self.column_at(c))
    }

    /// Column number `c`.
    pub fn column_at(&self, c: usize) -> Vec<f64> {
        let n = self.names.len();
        self.values
            .iter()
            .skip(c)
            .step_by(n.max(1))
            .copied()
            .collect()
    }

    /// Row number `r` (without time).
    pub fn row(&self, r: usize) -> &[f64] {
        let n = self.names.len();
        &self.values[r * n..(r + 1) * n]
    }

    /// The last value of column `name`.
    pub fn last(&self, name: &str) -> Option<f64> {
        let c = self.column_index(name)?;
        (!self.is_empty()).then(|| self.row(self.len() - 1)[c])
    }

    /// Write CSV text: header `time,<names>`, then one line per row. Numbers are the shortest
    /// text that reads back to the same `f64` (`NaN`, `inf` for non-finite values).
    pub fn write_csv_to(&self, mut w: impl Write) -> std::io::Result<()> {
        w.write_all(b"time")?;
        for n in &self.names {
            w.write_all(b",")?;
            write_field(&mut w, n)?;
        }
        w.write_all(b"\n")?;
        let mut num = zmij::Buffer::new();
        let mut line = Vec::with_capacity(32 * (self.names.len() + 1));
        for r in 0..self.len() {
            line.clear();
            line.extend_from_slice(num.format(self.time[r]).as_bytes());
            for &x in self.row(r) {
                line.push(b',');
                line.extend_from_slice(num.format(x).as_bytes());
            }
            line.push(b'\n');
            w.write_all(&line)?;
        }
        Ok(())
    }

    /// Write `path` atomically: the text goes to a temporary file in the same directory, which
    /// is then renamed over `path`. A reader (or a crash) never sees half a file.
    pub fn write_csv(&self, path: &Path) -> Result<()> {
        write_atomic(path, |w| self.write_csv_to(w))
    }

    /// Read a CSV written by [`Recording::write_csv`] (first column `time`).
    pub fn read_csv(path: &Path) -> Result<Recording> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let bad = |m: String| Error::Config(format!("{}: {m}", path.display()));
        let mut lines = text.lines();
        let header = lines.next().ok_or_else(|| bad("empty file".into()))?;
        let mut cols = split_csv_line(header).into_iter();
        if cols.next().as_deref() != Some("time") {
            return Err(bad("first column is not 'time'".into()));
        }
        let mut rec = Recording::new(cols.collect());
        let mut row = Vec::with_capacity(rec.names.len());
        for (i, line) in lines.enumerate() {
            if line.is_empty() {
                continue;
            }
            row.clear();
            for f in line.split(',') {
                row.push(
                    f.trim()
                        .parse::<f64>()
                        .map_err(|_| bad(format!("line {}: bad number '{f}'", i + 2)))?,
                );
            }
            if row.len() != rec.names.len() + 1 {
                return Err(bad(format!("line {}: {} fields", i + 2, row.len())));
            }
            rec.push(row[0], &row[1..]);
        }
        Ok(rec)
    }
}

/// Write a file through a temporary file in its directory and a rename. The file gets the
/// ordinary mode of a new file (0666 less the umask), not the temporary file's 0600.
pub fn write_atomic(
    path: &Path,
    f: impl FnOnce(&mut std::io::BufWriter<&mut std::fs::File>) -> std::io::Result<()>,
) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    let mut builder = tempfile::Builder::new();
    builder.prefix(".vtol-").suffix(".tmp");
    // A temporary file is created owner-only (0600); the file it becomes gets the mode any
    // new file gets, 0666 less the umask (which the kernel applies to this requested mode).
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
    let mut tmp = builder.tempfile_in(&dir).map_err(|e| Error::io(&dir, e))?;
    {
        let mut w = std::io::BufWriter::new(tmp.as_file_mut());
        f(&mut w).map_err(|e| Error::io(path, e))?;
        w.flush().map_err(|e| Error::io(path, e))?;
    }
    tmp.persist(path).map_err(|e| Error::io(path, e.error))?;
    Ok(())
}

fn write_field(w: &mut impl Write, s: &str) -> std::io::Result<()> {
    if s.contains([',', '"', '\n', '\r']) {
        write!(w, "\"{}\"", s.replace('"', "\"\""))
    } else {
        w.write_all(s.as_bytes())
    }
}

fn split_csv_line(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cur)),
            (c, _) => cur.push(c),
        }
    }
    out.push(cur);
    out
}
