//! SSD parsing: the subset the master runs, and clear errors for what it refuses.

use std::path::{Path, PathBuf};

use serde::Deserialize;
use serde::de::IgnoredAny;
use vtol::Error;
use vtol::fmu::VarType;
use vtol::master::Algorithm;
use vtol::ssd::{BASE_UNITS, ConnectorKind, DEFAULT_STEP, SystemStructure, Unit, parse_ssd};
use vtol::value::Value;

const HEAD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="test"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">"#;

/// A two-component system; `system_extra` goes inside <ssd:System>, `tail` after it.
fn doc(components: &str, connections: &str, tail: &str) -> String {
    format!(
        r#"{HEAD}
  <ssd:System name="sys">
    <ssd:Elements>{components}</ssd:Elements>
    <ssd:Connections>{connections}</ssd:Connections>
  </ssd:System>
  {tail}
</ssd:SystemStructureDescription>"#
    )
}

const COMPONENTS: &str = r#"
      <ssd:Component name="a" type="application/x-fmu-sharedlibrary" source="resources/a.fmu">
        <ssd:Connectors>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="u" kind="input"/>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="a">
                <ssv:Parameters>
                  <ssv:Parameter name="k"><ssv:Real value="2.5"/></ssv:Parameter>
                  <ssv:Parameter name="n"><ssv:Integer value="-3"/></ssv:Parameter>
                  <ssv:Parameter name="on"><ssv:Boolean value="true"/></ssv:Parameter>
                  <ssv:Parameter name="file"><ssv:String value="table.csv"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="b" source="resources/b.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"/>
          <ssd:Connector name="y" kind="output"/>
        </ssd:Connectors>
      </ssd:Component>"#;

const CONNECTIONS: &str = r#"
      <ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
      <ssd:Connection startElement="b" startConnector="y" endElement="a" endConnector="u"/>"#;

fn parse(text: &str) -> vtol::Result<SystemStructure> {
    parse_ssd(text, Path::new("test.ssd"))
}

fn parse_err(text: &str) -> String {
    match parse(text) {
        Ok(_) => panic!("expected an error"),
        Err(e) => {
            assert!(matches!(e, Error::Ssd { .. }), "not an SSD error: {e:?}");
            let s = e.to_string();
            assert!(
                s.starts_with("test.ssd: "),
                "error does not name the file: {s}"
            );
            s
        }
    }
}

#[test]
fn components_connectors_and_bindings() {
    let s = parse(&doc(COMPONENTS, CONNECTIONS, "")).unwrap();
    assert_eq!(s.name, "test");
    assert_eq!(s.system_name, "sys");
    assert_eq!(s.components.len(), 2);
    let a = &s.components[0];
    assert_eq!(a.name, "a");
    assert_eq!(a.source, "resources/a.fmu");
    assert_eq!(a.connectors.len(), 2);
    assert_eq!(a.connector("y").unwrap().kind, ConnectorKind::Output);
    assert_eq!(a.connector("u").unwrap().kind, ConnectorKind::Input);
    let p: Vec<(&str, &Value)> = a
        .parameters
        .iter()
        .map(|p| (p.name.as_str(), &p.value))
        .collect();
    assert_eq!(
        p,
        vec![
            ("k", &Value::Real(2.5)),
            ("n", &Value::Integer(-3)),
            ("on", &Value::Boolean(true)),
            ("file", &Value::String("table.csv".into())),
        ]
    );
    assert!(s.components[1].parameters.is_empty());
}

#[test]
fn connections_in_order() {
    let s = parse(&doc(COMPONENTS, CONNECTIONS, "")).unwrap();
    assert_eq!(s.connections.len(), 2);
    let c = &s.connections[0];
    assert_eq!(
        (
            c.start_element.as_str(),
            c.start_connector.as_str(),
            c.end_element.as_str(),
            c.end_connector.as_str()
        ),
        ("a", "y", "b", "u")
    );
    assert_eq!(s.connections[1].start_element, "b");
}

#[test]
fn default_experiment_and_master_annotation() {
    let tail = r#"<ssd:DefaultExperiment startTime="1.5" stopTime="4">
    <ssd:Annotations>
      <ssc:Annotation type="com.example.other"><x:Foo xmlns:x="urn:x" stepSize="9"/></ssc:Annotation>
      <ssc:Annotation type="org.vtol-fmu.master">
        <vtol:Master xmlns:vtol="urn:vtol-fmu:master" stepSize="0.002" algorithm="jacobi"/>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>"#;
    let s = parse(&doc(COMPONENTS, CONNECTIONS, tail)).unwrap();
    let de = &s.default_experiment;
    assert_eq!(de.start_time, 1.5);
    assert_eq!(de.stop_time, Some(4.0));
    assert_eq!(de.step_size, Some(0.002));
    assert_eq!(de.algorithm, Some(Algorithm::Jacobi));
}

#[test]
fn default_experiment_defaults() {
    let s = parse(&doc(COMPONENTS, CONNECTIONS, "")).unwrap();
    assert_eq!(s.default_experiment.start_time, 0.0);
    assert_eq!(s.default_experiment.stop_time, None);
    assert_eq!(s.default_experiment.step_size, None);
    assert_eq!(DEFAULT_STEP, 1e-3);
    // Without an annotation, an SSP 1.1/2.0 FixedStepMaster gives the step.
    let text = doc(COMPONENTS, CONNECTIONS, "").replace(
        "</ssd:Connections>",
        r#"</ssd:Connections><ssd:SimulationInformation><ssd:FixedStepMaster description="m" stepSize="0.004"/></ssd:SimulationInformation>"#,
    );
    assert_eq!(
        parse(&text).unwrap().default_experiment.step_size,
        Some(0.004)
    );
}

#[test]
fn system_level_bindings_apply_after_component_bindings() {
    let text = doc(COMPONENTS, CONNECTIONS, "").replace(
        r#"<ssd:System name="sys">"#,
        r#"<ssd:System name="sys"><ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="s"><ssv:Parameters>
            <ssv:Parameter name="a.k"><ssv:Real value="7"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#,
    );
    let s = parse(&text).unwrap();
    let a = &s.components[0];
    let last_k = a.parameters.iter().rev().find(|p| p.name == "k").unwrap();
    assert_eq!(last_k.value, Value::Real(7.0));
}

#[test]
fn binding_from_ssv_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("a.ssv"),
        r#"<?xml version="1.0"?>
<ssv:ParameterSet version="1.0" name="a" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters><ssv:Parameter name="k"><ssv:Real value="3.25"/></ssv:Parameter></ssv:Parameters>
</ssv:ParameterSet>"#,
    )
    .unwrap();
    let text = doc(COMPONENTS, CONNECTIONS, "").replace(
        r#"<ssd:Component name="b" source="resources/b.fmu">"#,
        r#"<ssd:Component name="b" source="resources/b.fmu"><ssd:ParameterBindings><ssd:ParameterBinding source="a.ssv"/></ssd:ParameterBindings>"#,
    );
    // Connectors must come first in SSD order; the parser does not mind the order.
    let ssd = dir.path().join("s.ssd");
    std::fs::write(&ssd, &text).unwrap();
    let s = SystemStructure::from_file(&ssd).unwrap();
    assert_eq!(s.components[1].parameters[0].value, Value::Real(3.25));

    std::fs::remove_file(dir.path().join("a.ssv")).unwrap();
    let e = SystemStructure::from_file(&ssd).unwrap_err().to_string();
    assert!(e.contains("a.ssv"), "{e}");
}

#[test]
fn the_shipped_plant_system_parses() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/systems/tailsitter_plant.ssd");
    let s = SystemStructure::from_file(&path).unwrap();
    let names: Vec<&str> = s.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["dynamics", "aero", "wind"]);
    assert_eq!(s.components[0].source, "resources/tailsitter_dynamics.fmu");
    assert_eq!(s.connections.len(), 22);
    assert_eq!(s.default_experiment.start_time, 0.0);
    assert_eq!(s.default_experiment.stop_time, Some(10.0));
    assert_eq!(s.default_experiment.step_size, Some(0.001));
    // fmpy sets every declared input every step: each input connector must be connected.
    for c in &s.components {
        for k in c
            .connectors
            .iter()
            .filter(|k| k.kind == ConnectorKind::Input)
        {
            assert!(
                s.connections
                    .iter()
                    .any(|x| x.end_element == c.name && x.end_connector == k.name),
                "input {}.{} is declared but not connected",
                c.name,
                k.name
            );
        }
    }
    let wind = s.component("wind").unwrap();
    assert!(
        wind.parameters
            .iter()
            .any(|p| p.name == "seed" && p.value == Value::Integer(1))
    );
}

#[test]
fn malformed_xml_reports_line_and_column() {
    let text = doc(COMPONENTS, CONNECTIONS, "").replace("</ssd:Elements>", "</ssd:Elementz>");
    let e = parse_err(&text);
    assert!(e.contains("line"), "{e}");
    let truncated = &doc(COMPONENTS, CONNECTIONS, "")[..400];
    let e = parse_err(truncated);
    assert!(
        e.contains("malformed XML") || e.contains("unexpected end"),
        "{e}"
    );
}

#[test]
fn wrong_root_element() {
    let e = parse_err(r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0"/>"#);
    assert!(e.contains("SystemStructureDescription"), "{e}");
}

#[test]
fn missing_version_or_system() {
    let e = parse_err(
        r#"<ssd:SystemStructureDescription name="x" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"><ssd:System name="s"/></ssd:SystemStructureDescription>"#,
    );
    assert!(e.contains("version"), "{e}");
    let e = parse_err(&format!("{HEAD}</ssd:SystemStructureDescription>"));
    assert!(e.contains("no <ssd:System>"), "{e}");
}

#[test]
fn missing_source_names_the_component() {
    let text = doc(COMPONENTS, CONNECTIONS, "").replace(r#" source="resources/b.fmu""#, "");
    let e = parse_err(&text);
    assert!(
        e.contains(r#"<ssd:Component name="b">"#) && e.contains("source"),
        "{e}"
    );
}

#[test]
fn root_system_connectors_are_refused() {
    let text = doc(COMPONENTS, CONNECTIONS, "").replace(
        r#"<ssd:System name="sys">"#,
        r#"<ssd:System name="sys"><ssd:Connectors><ssd:Connector name="in" kind="input"/></ssd:Connectors>"#,
    );
    let e = parse_err(&text);
    assert!(e.contains("root system"), "{e}");
    // A connection to the system itself (no element) is refused too.
    let conns = r#"<ssd:Connection startConnector="in" endElement="a" endConnector="u"/>"#;
    let e = parse_err(&doc(COMPONENTS, conns, ""));
    assert!(e.contains("root system"), "{e}");
}

#[test]
fn connection_to_unknown_component_or_connector() {
    let conns =
        r#"<ssd:Connection startElement="a" startConnector="y" endElement="c" endConnector="u"/>"#;
    let e = parse_err(&doc(COMPONENTS, conns, ""));
    assert!(e.contains("no component named 'c'"), "{e}");
    let conns =
        r#"<ssd:Connection startElement="a" startConnector="z" endElement="b" endConnector="u"/>"#;
    let e = parse_err(&doc(COMPONENTS, conns, ""));
    assert!(e.contains("declares no connector 'z'"), "{e}");
}

#[test]
fn connection_direction_and_duplicates() {
    let conns =
        r#"<ssd:Connection startElement="a" startConnector="u" endElement="b" endConnector="u"/>"#;
    let e = parse_err(&doc(COMPONENTS, conns, ""));
    assert!(e.contains("must be an output"), "{e}");
    let conns = r#"<ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
        <ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>"#;
    let e = parse_err(&doc(COMPONENTS, conns, ""));
    assert!(e.contains("already connected"), "{e}");
}

#[test]
fn unsupported_features_are_refused() {
    let conns = r#"<ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"><ssc:LinearTransformation factor="2"/></ssd:Connection>"#;
    let e = parse_err(&doc(COMPONENTS, conns, ""));
    assert!(e.contains("transformation"), "{e}");
    let nested = format!(r#"{COMPONENTS}<ssd:System name="inner"/>"#);
    let e = parse_err(&doc(&nested, CONNECTIONS, ""));
    assert!(e.contains("nested"), "{e}");
    let text =
        doc(COMPONENTS, CONNECTIONS, "").replace(r#"kind="input"/>"#, r#"kind="sideways"/>"#);
    let e = parse_err(&text);
    assert!(e.contains("unknown kind 'sideways'"), "{e}");
}

#[test]
fn bad_values_name_the_parameter() {
    let text = doc(COMPONENTS, CONNECTIONS, "").replace(r#"value="2.5""#, r#"value="fast""#);
    let e = parse_err(&text);
    assert!(
        e.contains(r#"<ssv:Parameter name="k">"#) && e.contains("fast"),
        "{e}"
    );
    let text = doc(COMPONENTS, CONNECTIONS, "").replace(r#"value="-3""#, r#"value="1.5""#);
    let e = parse_err(&text);
    assert!(e.contains("not an integer"), "{e}");
    let tail = r#"<ssd:DefaultExperiment startTime="2" stopTime="1"/>"#;
    let e = parse_err(&doc(COMPONENTS, CONNECTIONS, tail));
    assert!(e.contains("before startTime"), "{e}");
    let tail = r#"<ssd:DefaultExperiment stopTime="soon"/>"#;
    let e = parse_err(&doc(COMPONENTS, CONNECTIONS, tail));
    assert!(e.contains("stopTime"), "{e}");
}

#[test]
fn duplicate_component_names() {
    let comps = format!(r#"{COMPONENTS}<ssd:Component name="a" source="resources/c.fmu"/>"#);
    let e = parse_err(&doc(&comps, CONNECTIONS, ""));
    assert!(e.contains("duplicate component"), "{e}");
}

#[test]
fn missing_fmu_names_the_component_and_how_to_build_it() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = dir.path().join("s.ssd");
    let comps = r#"<ssd:Component name="ghost" source="resources/definitely_missing_unit.fmu"/>"#;
    std::fs::write(&ssd, doc(comps, "", "")).unwrap();
    let e = vtol::System::load(&ssd).unwrap_err().to_string();
    assert!(e.contains(r#"<ssd:Component name="ghost""#), "{e}");
    assert!(
        e.contains("cargo xtask fmus") && e.contains("VTOL_FMU_DIR"),
        "{e}"
    );
}

#[test]
fn bad_system_files() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = dir.path().join("broken.ssp");
    std::fs::write(&ssp, b"not a zip").unwrap();
    let e = vtol::System::load(&ssp).unwrap_err().to_string();
    assert!(e.contains("broken.ssp") && e.contains("zip"), "{e}");
    let e = vtol::System::load(dir.path().join("system.txt"))
        .unwrap_err()
        .to_string();
    assert!(e.contains(".ssd or .ssp"), "{e}");
    let e = vtol::System::load(dir.path().join("absent.ssd"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("absent.ssd"), "{e}");
}

// ---------------------------------------------------------------------------------------------
// Connector types and units (SSP 1.0 `ssc:Real unit`, `ssd:Units`).

const UNITS: &str = r#"<ssd:Units>
    <ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit>
    <ssc:Unit name="m/s"><ssc:BaseUnit m="1" s="-1"/></ssc:Unit>
    <ssc:Unit name="km"><ssc:BaseUnit m="1" factor="1000"/></ssc:Unit>
    <ssc:Unit name="N.m"><ssc:BaseUnit kg="1" m="2" s="-2"/></ssc:Unit>
    <ssc:Unit name="J"><ssc:BaseUnit kg="1" m="2" s="-2"/></ssc:Unit>
  </ssd:Units>"#;

/// `a.y` (output) → `b.u` (input), the two connectors typed by `ya` and `ub`.
fn typed(ya: &str, ub: &str) -> String {
    let comps = format!(
        r#"<ssd:Component name="a" source="resources/a.fmu"><ssd:Connectors>
          <ssd:Connector name="y" kind="output">{ya}</ssd:Connector>
          <ssd:Connector name="n" kind="output"><ssc:Integer/></ssd:Connector>
          <ssd:Connector name="on" kind="output"><ssc:Boolean/></ssd:Connector>
          <ssd:Connector name="file" kind="parameter"><ssc:String/></ssd:Connector>
        </ssd:Connectors></ssd:Component>
        <ssd:Component name="b" source="resources/b.fmu"><ssd:Connectors>
          <ssd:Connector name="u" kind="input">{ub}</ssd:Connector>
        </ssd:Connectors></ssd:Component>"#
    );
    let conns =
        r#"<ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>"#;
    doc(&comps, conns, UNITS)
}

#[test]
fn typed_connectors_and_the_units_block() {
    let s = parse(&typed(r#"<ssc:Real unit="m"/>"#, r#"<ssc:Real unit="m"/>"#)).unwrap();
    let a = &s.components[0];
    let y = a.connector("y").unwrap();
    assert_eq!((y.ty, y.unit.as_deref()), (Some(VarType::Real), Some("m")));
    assert_eq!(a.connector("n").unwrap().ty, Some(VarType::Integer));
    assert_eq!(a.connector("on").unwrap().ty, Some(VarType::Boolean));
    let file = a.connector("file").unwrap();
    assert_eq!(
        (file.ty, file.unit.as_deref()),
        (Some(VarType::String), None)
    );
    assert_eq!(s.units.len(), 5);
    assert_eq!(
        s.unit("m/s"),
        Some(&Unit {
            name: "m/s".into(),
            exponents: [0, 1, -1, 0, 0, 0, 0, 0],
            factor: 1.0,
            offset: 0.0
        })
    );
    assert_eq!(s.unit("km").unwrap().factor, 1000.0);
    // Untyped connectors stay valid SSP: the type then comes from the FMU.
    let s = parse(&doc(COMPONENTS, CONNECTIONS, "")).unwrap();
    let u = s.components[0].connector("u").unwrap();
    assert_eq!((u.ty, &u.unit), (None, &None));
    assert!(s.units.is_empty());
}

#[test]
fn a_unit_must_be_declared() {
    let e = parse_err(&typed(r#"<ssc:Real unit="ft"/>"#, r#"<ssc:Real/>"#));
    assert!(
        e.contains(r#"<ssd:Component name="a"> <ssd:Connector name="y">"#)
            && e.contains("unit 'ft' is not declared in <ssd:Units>"),
        "{e}"
    );
    let e = parse_err(
        &typed(r#"<ssc:Real/>"#, r#"<ssc:Real/>"#)
            .replace(r#"<ssc:Unit name="J">"#, r#"<ssc:Unit name="m">"#),
    );
    assert!(e.contains(r#"<ssc:Unit name="m">: declared twice"#), "{e}");
    let e = parse_err(
        &typed(r#"<ssc:Real/>"#, r#"<ssc:Real/>"#).replace(r#"m="1" s="-1""#, r#"m="1" s="-0.5""#),
    );
    assert!(e.contains("s: '-0.5' is not an integer exponent"), "{e}");
}

#[test]
fn one_supported_type_per_connector() {
    let e = parse_err(&typed(r#"<ssc:Real unit="m"/><ssc:Integer/>"#, ""));
    assert!(
        e.contains(r#"<ssd:Connector name="y">"#) && e.contains("<ssc:Real> and <ssc:Integer>"),
        "{e}"
    );
    let e = parse_err(&typed(r#"<ssc:Enumeration name="modes"/>"#, ""));
    assert!(
        e.contains(r#"<ssd:Connector name="y">"#)
            && e.contains("<ssc:Enumeration> connectors are not supported"),
        "{e}"
    );
}

#[test]
fn connections_join_one_unit_or_none() {
    // Same quantity and scale under another name: nothing to convert.
    parse(&typed(
        r#"<ssc:Real unit="N.m"/>"#,
        r#"<ssc:Real unit="J"/>"#,
    ))
    .unwrap();
    // One side without a unit takes the other's.
    parse(&typed(r#"<ssc:Real unit="m"/>"#, r#"<ssc:Real/>"#)).unwrap();
    let e = parse_err(&typed(
        r#"<ssc:Real unit="m"/>"#,
        r#"<ssc:Real unit="m/s"/>"#,
    ));
    assert!(
        e.contains(r#"startElement="a" startConnector="y""#)
            && e.contains("joins 'y' in m to 'u' in m/s, different quantities"),
        "{e}"
    );
    let e = parse_err(&typed(
        r#"<ssc:Real unit="km"/>"#,
        r#"<ssc:Real unit="m"/>"#,
    ));
    assert!(e.contains("needs a unit conversion"), "{e}");
}

#[test]
fn osp_step_annotation_and_agreement_with_ours() {
    let osp = |h: &str| {
        format!(
            r#"<ssc:Annotation type="com.opensimulationplatform" xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">
          <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{h}"/></osp:Algorithm>
        </ssc:Annotation>"#
        )
    };
    let ours = r#"<ssc:Annotation type="org.vtol-fmu.master">
          <vtol:Master xmlns:vtol="urn:vtol-fmu:master" stepSize="0.002"/>
        </ssc:Annotation>"#;
    let tail = |a: &str| {
        format!(
            r#"<ssd:DefaultExperiment><ssd:Annotations>{a}</ssd:Annotations></ssd:DefaultExperiment>"#
        )
    };
    let s = parse(&doc(COMPONENTS, CONNECTIONS, &tail(&osp("4e-3")))).unwrap();
    assert_eq!(s.default_experiment.step_size, Some(0.004));
    let both = tail(&format!("{}{ours}", osp("2e-3")));
    let s = parse(&doc(COMPONENTS, CONNECTIONS, &both)).unwrap();
    assert_eq!(s.default_experiment.step_size, Some(0.002));
    let e = parse_err(&doc(
        COMPONENTS,
        CONNECTIONS,
        &tail(&format!("{}{ours}", osp("1e-3"))),
    ));
    assert!(
        e.contains("stepSize is 0.002")
            && e.contains("baseStepSize is 0.001")
            && e.contains("disagree"),
        "{e}"
    );
}

fn shipped_systems() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/systems");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "ssd"))
        .collect();
    v.sort();
    assert_eq!(v.len(), 7, "{v:?}");
    v
}

/// OSP libcosim refuses a connector without a type, and reads its step only from its own
/// annotation; SSP 1.0 wants every unit a connector names declared.
#[test]
fn shipped_systems_type_every_connector_and_tell_libcosim_the_step() {
    for path in shipped_systems() {
        let s = SystemStructure::from_file(&path).unwrap();
        let mut used = Vec::new();
        for c in &s.components {
            for k in &c.connectors {
                assert!(
                    k.ty.is_some(),
                    "{}: {}.{} has no type",
                    path.display(),
                    c.name,
                    k.name
                );
                used.extend(k.unit.clone());
            }
        }
        for u in &s.units {
            assert!(
                used.contains(&u.name),
                "{}: unit '{}' is unused",
                path.display(),
                u.name
            );
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let without_ours = text.replace(r#"type="org.vtol-fmu.master""#, r#"type="other""#);
        let osp = parse_ssd(&without_ours, &path).unwrap();
        assert_eq!(
            osp.default_experiment.step_size,
            s.default_experiment.step_size,
            "{}: the OSP annotation carries the step",
            path.display()
        );
    }
}

// ----- against the FMUs (`cargo xtask fmus`; skipped without them unless VTOL_REQUIRE_FMUS)

fn fmus_built() -> Option<PathBuf> {
    let mut dirs: Vec<PathBuf> = Vec::new();
    dirs.extend(std::env::var_os("VTOL_FMU_DIR").map(PathBuf::from));
    dirs.extend(std::env::var_os("CARGO_TARGET_DIR").map(|d| PathBuf::from(d).join("fmu")));
    dirs.push(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu"));
    let found = dirs
        .into_iter()
        .find(|d| d.join("tailsitter_dynamics.fmu").is_file());
    if found.is_none() {
        assert!(
            std::env::var_os("VTOL_REQUIRE_FMUS").is_none(),
            "unit FMUs not built (run `cargo xtask fmus`)"
        );
        eprintln!("skipped: unit FMUs not built (run `cargo xtask fmus`)");
    }
    found
}

/// The part of `modelDescription.xml` that a connector must repeat.
#[derive(Deserialize)]
struct ModelDescription {
    #[serde(rename = "UnitDefinitions")]
    units: Option<MdUnits>,
    #[serde(rename = "ModelVariables")]
    variables: MdVariables,
}

#[derive(Deserialize)]
struct MdUnits {
    #[serde(rename = "Unit", default)]
    units: Vec<MdUnit>,
}

#[derive(Deserialize)]
struct MdUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit")]
    base: MdBaseUnit,
}

#[derive(Deserialize)]
struct MdBaseUnit {
    #[serde(rename = "@kg", default)]
    kg: i32,
    #[serde(rename = "@m", default)]
    m: i32,
    #[serde(rename = "@s", default)]
    s: i32,
    #[serde(rename = "@A", default)]
    ampere: i32,
    #[serde(rename = "@K", default)]
    kelvin: i32,
    #[serde(rename = "@mol", default)]
    mol: i32,
    #[serde(rename = "@cd", default)]
    cd: i32,
    #[serde(rename = "@rad", default)]
    rad: i32,
    #[serde(rename = "@factor")]
    factor: Option<f64>,
    #[serde(rename = "@offset")]
    offset: Option<f64>,
}

#[derive(Deserialize)]
struct MdVariables {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<MdVariable>,
}

#[derive(Deserialize)]
struct MdVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Real")]
    real: Option<MdReal>,
    #[serde(rename = "Integer")]
    integer: Option<IgnoredAny>,
    #[serde(rename = "Boolean")]
    boolean: Option<IgnoredAny>,
    #[serde(rename = "String")]
    string: Option<IgnoredAny>,
}

#[derive(Deserialize)]
struct MdReal {
    #[serde(rename = "@unit")]
    unit: Option<String>,
}

impl MdVariable {
    /// The `ssd:Connector` type element that repeats this variable's type and unit.
    fn connector_type(&self) -> String {
        match (&self.real, &self.integer, &self.boolean, &self.string) {
            (Some(MdReal { unit: Some(u) }), ..) => format!(r#"<ssc:Real unit="{u}"/>"#),
            (Some(_), ..) => "<ssc:Real/>".into(),
            (_, Some(_), ..) => "<ssc:Integer/>".into(),
            (_, _, Some(_), _) => "<ssc:Boolean/>".into(),
            _ => "<ssc:String/>".into(),
        }
    }
}

fn unit_of(u: &MdUnit) -> Unit {
    let b = &u.base;
    Unit {
        name: u.name.clone(),
        exponents: [b.kg, b.m, b.s, b.ampere, b.kelvin, b.mol, b.cd, b.rad],
        factor: b.factor.unwrap_or(1.0),
        offset: b.offset.unwrap_or(0.0),
    }
}

fn connector_text(ty: Option<VarType>, unit: Option<&str>) -> String {
    match (ty, unit) {
        (Some(VarType::Real), Some(u)) => format!(r#"<ssc:Real unit="{u}"/>"#),
        (Some(t), _) => format!("<ssc:{t:?}/>"),
        (None, _) => "no type".into(),
    }
}

/// The committed connector types and units are the FMUs' own declarations, so they cannot
/// drift: every connector repeats its variable's type and unit, and every `ssc:Unit` equals the
/// `UnitDefinitions` entry of each FMU whose connectors use it.
#[test]
fn shipped_connectors_repeat_their_fmus_declarations() {
    if fmus_built().is_none() {
        return;
    }
    assert_eq!(BASE_UNITS, ["kg", "m", "s", "A", "K", "mol", "cd", "rad"]);
    let mut wrong = Vec::new();
    for path in shipped_systems() {
        let system = vtol::System::load(&path).unwrap();
        let s = &system.structure;
        for c in &s.components {
            let fmu = system.fmu_of(&c.name).unwrap();
            let xml = std::fs::read_to_string(
                fmi::traits::FmiImport::archive_path(&fmu.import).join("modelDescription.xml"),
            )
            .unwrap();
            let md: ModelDescription = quick_xml::de::from_str(&xml).unwrap();
            let defs: Vec<Unit> = md
                .units
                .iter()
                .flat_map(|u| &u.units)
                .map(unit_of)
                .collect();
            for k in &c.connectors {
                let v = md
                    .variables
                    .variables
                    .iter()
                    .find(|v| v.name == k.name)
                    .unwrap();
                let want = v.connector_type();
                let have = connector_text(k.ty, k.unit.as_deref());
                if have != want {
                    wrong.push(format!(
                        "{}: {}.{} has {have}, the FMU declares {want}",
                        path.display(),
                        c.name,
                        k.name
                    ));
                }
                let Some(u) = &k.unit else { continue };
                let def = defs.iter().find(|d| d.name == *u);
                if def != s.unit(u) {
                    wrong.push(format!(
                        "{}: <ssc:Unit name=\"{u}\"> is {:?}, {} defines {def:?}",
                        path.display(),
                        s.unit(u),
                        fmu.path.display()
                    ));
                }
            }
        }
    }
    wrong.dedup();
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn a_type_that_disagrees_with_the_fmu_names_component_and_connector() {
    let Some(dir) = fmus_built() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let ssd = tmp.path().join("s.ssd");
    let source = dir.join("tailsitter_dynamics.fmu").canonicalize().unwrap();
    let comps = format!(
        r#"<ssd:Component name="body" source="{}"><ssd:Connectors>
          <ssd:Connector name="position[1]" kind="output"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="thrust" kind="input"><ssc:Integer/></ssd:Connector>
        </ssd:Connectors></ssd:Component>"#,
        source.display()
    );
    let units = r#"<ssd:Units><ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit></ssd:Units>"#;
    std::fs::write(&ssd, doc(&comps, "", units)).unwrap();
    let e = vtol::System::load(&ssd).unwrap_err().to_string();
    assert!(
        e.contains(r#"<ssd:Component name="body">"#)
            && e.contains(
                "connector 'thrust' is declared <ssc:Integer> but the FMU variable is Real"
            ),
        "{e}"
    );
    std::fs::write(
        &ssd,
        doc(&comps.replace("<ssc:Integer/>", "<ssc:Real/>"), "", units),
    )
    .unwrap();
    vtol::System::load(&ssd).unwrap();
}
