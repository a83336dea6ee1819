//! The FMI 2 FMUs keep their interface: every unit's packaged modelDescription.xml declares the
//! same variables (name, value reference, type, causality, variability, initial, unit, start,
//! range) and the same ModelStructure as the description committed in
//! `tests/fmi2_descriptions/<unit>.xml`. Value references are promised stable (ARCHITECTURE.md
//! §3.5) and now follow from declaration order, so a reordered or inserted declaration shows
//! up here. Descriptions, the GUID and the capability flags may change and are not compared.
//!
//! After a deliberate interface change (a new variable), refresh the committed file from the
//! built FMU: `unzip -p target/fmu/<unit>.fmu modelDescription.xml > tests/fmi2_descriptions/<unit>.xml`.

mod common;

use quick_xml::events::{BytesStart, Event};
use std::io::Read;

/// Attributes that may change without changing the interface.
const IGNORED: &[&str] = &[
    "description",
    "guid",
    "providesDirectionalDerivative",
    "generationDateAndTime",
];

/// The interface part of a model description as sorted lines: one per variable (its
/// attributes and those of its type element, the ignored ones dropped) and one per
/// ModelStructure entry, with indices resolved to variable names. The order of
/// `<ModelVariables>` is not part of the interface (importers address variables by name and
/// value reference), so it is not compared.
fn interface(xml: &str) -> Vec<String> {
    let (variables, structure) = parse(xml);
    let name = |index: &str| -> String {
        index
            .parse::<usize>()
            .ok()
            .and_then(|i| variables.get(i.wrapping_sub(1)))
            .map_or_else(|| format!("#{index}"), |(n, _)| n.clone())
    };
    // A derivative names its state by index: compare the state's name.
    let state_by_name = |attrs: &str| -> String {
        match attrs.split_once("derivative=\"") {
            Some((head, tail)) => {
                let (index, rest) = tail.split_once('"').unwrap_or((tail, ""));
                format!("{head}derivative=\"{}\"{rest}", name(index))
            }
            None => attrs.to_string(),
        }
    };
    let mut lines: Vec<String> = variables
        .iter()
        .map(|(n, attrs)| format!("variable {n}: {}", state_by_name(attrs)))
        .collect();
    for (section, index, dependencies) in &structure {
        let mut deps: Vec<String> = dependencies
            .as_deref()
            .map(|d| d.split_whitespace().map(name).collect())
            .unwrap_or_default();
        deps.sort();
        let listed = if dependencies.is_some() {
            ""
        } else {
            " (not listed)"
        };
        lines.push(format!(
            "{section} {} <- {}{listed}",
            name(index),
            deps.join(" ")
        ));
    }
    lines.sort();
    lines
}

type Variables = Vec<(String, String)>;
type Structure = Vec<(String, String, Option<String>)>;

/// The variables in document order (name, attributes) and the ModelStructure entries
/// (section, index, dependencies).
fn parse(xml: &str) -> (Variables, Structure) {
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut variables, mut structure) = (Vec::new(), Vec::new());
    let mut section = String::new();
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Start(e) | Event::Empty(e) => {
                let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                match tag.as_str() {
                    "ScalarVariable" => {
                        let name = attribute(&e, "name").unwrap_or_default();
                        variables.push((name, attributes(&e)));
                    }
                    "Real" | "Integer" | "Boolean" | "String" => {
                        if let Some((_, attrs)) = variables.last_mut() {
                            attrs.push_str(&format!(" <{tag} {}>", attributes(&e)));
                        }
                    }
                    "Outputs" | "Derivatives" | "InitialUnknowns" => section = tag,
                    "Unknown" => structure.push((
                        section.clone(),
                        attribute(&e, "index").unwrap_or_default(),
                        attribute(&e, "dependencies"),
                    )),
                    _ => {}
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    (variables, structure)
}

fn attribute(e: &BytesStart, key: &str) -> Option<String> {
    e.attributes()
        .filter_map(Result::ok)
        .find(|a| a.key.as_ref() == key.as_bytes())
        .map(|a| String::from_utf8_lossy(&a.value).into_owned())
}

/// Sorted attributes, the ignored ones dropped.
fn attributes(e: &BytesStart) -> String {
    let mut attrs: Vec<String> = e
        .attributes()
        .map(|a| a.expect("attribute"))
        .filter(|a| {
            let key = String::from_utf8_lossy(a.key.as_ref());
            !IGNORED.contains(&key.as_ref())
        })
        .map(|a| {
            format!(
                "{}=\"{}\"",
                String::from_utf8_lossy(a.key.as_ref()),
                String::from_utf8_lossy(&a.value)
            )
        })
        .collect();
    attrs.sort();
    attrs.join(" ")
}

fn packaged_description(unit: &str) -> String {
    let file = std::fs::File::open(common::fmu_path(unit)).expect("open FMU");
    let mut zip = zip::ZipArchive::new(file).expect("FMU is a zip archive");
    let mut text = String::new();
    zip.by_name("modelDescription.xml")
        .expect("modelDescription.xml in the FMU")
        .read_to_string(&mut text)
        .expect("UTF-8 model description");
    text
}

#[test]
fn every_fmi2_unit_keeps_its_committed_interface() {
    let dir = common::workspace().join("tests/fmi2_descriptions");
    let mut failures = Vec::new();
    for unit in common::units() {
        let committed = dir.join(format!("{unit}.xml"));
        let Ok(committed) = std::fs::read_to_string(&committed) else {
            failures.push(format!(
                "{unit}: no committed description {}",
                committed.display()
            ));
            continue;
        };
        let (want, got) = (
            interface(&committed),
            interface(&packaged_description(&unit)),
        );
        let missing: Vec<&String> = want.iter().filter(|l| !got.contains(l)).collect();
        let extra: Vec<&String> = got.iter().filter(|l| !want.contains(l)).collect();
        if !missing.is_empty() || !extra.is_empty() {
            failures.push(format!(
                "{unit}: committed but not packaged:\n  {}\npackaged but not committed:\n  {}",
                missing
                    .iter()
                    .take(5)
                    .map(|s| s.as_str())
                    .collect::<Vec<_>>()
                    .join("\n  "),
                extra
                    .iter()
                    .take(5)
                    .map(|s| s.as_str())
                    .collect::<Vec<_>>()
                    .join("\n  ")
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_comparison_sees_a_moved_value_reference_but_not_a_new_order() {
    let xml = r#"<fmiModelDescription><ModelVariables>
        <ScalarVariable name="x" valueReference="1" description="a"><Real/></ScalarVariable>
        <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
        </ModelVariables><ModelStructure><Outputs><Unknown index="2" dependencies="1"/></Outputs>
        </ModelStructure></fmiModelDescription>"#;
    let moved = xml.replace("valueReference=\"1\"", "valueReference=\"3\"");
    let redescribed = xml.replace("description=\"a\"", "description=\"b\"");
    let reordered = r#"<fmiModelDescription><ModelVariables>
        <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
        <ScalarVariable name="x" valueReference="1" description="a"><Real/></ScalarVariable>
        </ModelVariables><ModelStructure><Outputs><Unknown index="1" dependencies="2"/></Outputs>
        </ModelStructure></fmiModelDescription>"#;
    let rewired = xml.replace("dependencies=\"1\"", "dependencies=\"\"");
    assert_ne!(interface(xml), interface(&moved));
    assert_ne!(interface(xml), interface(&rewired));
    assert_eq!(interface(xml), interface(&redescribed));
    assert_eq!(interface(xml), interface(reordered));
}
