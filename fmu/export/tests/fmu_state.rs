//! FMU states carry the identity of the instance that took them: the serialized header (magic,
//! format version, GUID, interface, body length, CRC-64 of the body) and the in-memory header
//! (GUID hash and interface at offset 0). Anything else is refused, saying which part is wrong,
//! and no byte string makes deserialization panic.

mod common;

use common::Fmu;
use common::units::{Oscillator, Sampler, oscillator, sampler};
use fmu_export::ffi::{CO_SIMULATION, FmuState, MODEL_EXCHANGE, Status};
use fmu_export::state::{STATE_FORMAT_VERSION, STATE_MAGIC, checksum};
use fmu_export::{Exported, api};

/// Offsets in a serialized state of a unit whose GUID has `g` bytes.
struct Layout {
    version: usize,
    guid: usize,
    interface: usize,
    length: usize,
    sum: usize,
    body: usize,
}

fn layout(g: usize) -> Layout {
    let version = STATE_MAGIC.len();
    let guid = version + 4 + 2;
    let interface = guid + g;
    Layout {
        version,
        guid,
        interface,
        length: interface + 1,
        sum: interface + 9,
        body: interface + 17,
    }
}

fn stepped_oscillator(kind: fmu_export::ffi::FmiType) -> Fmu<Oscillator> {
    let fmu = Fmu::<Oscillator>::new(kind);
    assert_eq!(fmu.set(oscillator::U, 0.3), Status::Ok);
    fmu.init();
    if kind == CO_SIMULATION {
        for k in 0..25 {
            assert_eq!(fmu.do_step(k as f64 * 0.02, 0.02), Status::Ok);
        }
    }
    fmu
}

fn run(fmu: &Fmu<Oscillator>) -> [u64; 3] {
    for k in 25..60 {
        assert_eq!(
            fmu.do_step(k as f64 * 0.02, 0.02),
            Status::Ok,
            "{:?}",
            fmu.messages()
        );
    }
    [oscillator::X, oscillator::X + 1, oscillator::SAMPLED].map(|vr| fmu.get(vr).to_bits())
}

#[test]
fn a_serialized_state_has_the_documented_header_and_round_trips_bit_exactly() {
    let fmu = stepped_oscillator(CO_SIMULATION);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let guid = &Oscillator::description().unwrap().guid;
    let at = layout(guid.len());
    assert_eq!(&bytes[..at.version], STATE_MAGIC);
    assert_eq!(
        bytes[at.version..at.version + 4],
        STATE_FORMAT_VERSION.to_le_bytes()
    );
    assert_eq!(
        bytes[at.guid - 2..at.guid],
        (guid.len() as u16).to_le_bytes()
    );
    assert_eq!(&bytes[at.guid..at.interface], guid.as_bytes());
    assert_eq!(bytes[at.interface], 1, "Co-Simulation");
    let body = &bytes[at.body..];
    assert_eq!(bytes[at.length..at.sum], (body.len() as u64).to_le_bytes());
    assert_eq!(bytes[at.sum..at.body], checksum(body).to_le_bytes());

    let first = run(&fmu);
    let other = Fmu::<Oscillator>::new(CO_SIMULATION);
    other.init();
    let (status, restored) = other.deserialize(&bytes);
    assert_eq!(status, Status::Ok, "{:?}", other.messages());
    assert_eq!(other.set_state(restored), Status::Ok);
    assert_eq!(run(&other), first, "deserialized into a fresh instance");
    assert_eq!(fmu.set_state(state), Status::Ok);
    assert_eq!(run(&fmu), first, "restored in place");
    assert_eq!(other.free_state(restored), Status::Ok);
    assert_eq!(fmu.free_state(state), Status::Ok);
}

#[test]
fn every_part_of_a_wrong_header_is_refused_by_name() {
    let fmu = stepped_oscillator(CO_SIMULATION);
    let state = fmu.get_state();
    let good = fmu.serialize(state);
    let at = layout(Oscillator::description().unwrap().guid.len());
    let refused = |bytes: &[u8], why: &str| {
        fmu.clear();
        let (status, s) = fmu.deserialize(bytes);
        assert_eq!(status, Status::Error, "{why}");
        assert!(s.is_null());
        let m = fmu.last();
        assert!(m.starts_with("fmi2DeSerializeFMUstate: "), "{m}");
        assert!(m.contains(why), "expected '{why}' in: {m}");
    };
    let mut b = good.clone();
    b[0] = b'V';
    refused(&b, "no 'vtol-fmu-state' header");
    let mut b = good.clone();
    b[at.version] = 2;
    refused(&b, "format version 2; this FMU reads version 1");
    let mut b = good.clone();
    b[at.guid + 3] ^= 1;
    refused(&b, "belongs to the FMU with GUID");
    let mut b = good.clone();
    b[at.interface] = 0;
    refused(
        &b,
        "taken by a Model Exchange instance; this instance is Co-Simulation",
    );
    refused(&good[..good.len() - 1], "declares a body of");
    let mut b = good.clone();
    b.push(0);
    refused(&b, "declares a body of");
    let mut b = good.clone();
    *b.last_mut().unwrap() ^= 0x40;
    refused(&b, "fails its checksum");
    refused(
        &good[..at.sum + 3],
        "ends inside its header (at the checksum)",
    );
    refused(&[], "ends inside its header (at the magic)");
    refused(b"garbage", "ends inside its header");

    // A state of another unit names that unit's GUID.
    let sampler = Fmu::<Sampler>::new(CO_SIMULATION);
    sampler.init();
    let foreign = sampler.serialize(sampler.get_state());
    refused(&foreign, &Sampler::description().unwrap().guid);

    // A Model Exchange body relabelled Co-Simulation passes the header (the checksum covers the
    // body), but its mode is not one of a Co-Simulation instance.
    let me = stepped_oscillator(MODEL_EXCHANGE);
    let mut b = me.serialize(me.get_state());
    assert_eq!(b[at.interface], 0);
    b[at.interface] = 1;
    refused(&b, "is not a state of a CoSimulation instance");
    assert_eq!(
        fmu.do_step(0.5, 0.02),
        Status::Ok,
        "the instance is still usable"
    );
}

#[test]
fn no_byte_string_makes_deserialization_panic() {
    let fmu = stepped_oscillator(CO_SIMULATION);
    let good = fmu.serialize(fmu.get_state());
    let at = layout(Oscillator::description().unwrap().guid.len());
    // xorshift64*: seeded, reproducible.
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        seed ^= seed >> 12;
        seed ^= seed << 25;
        seed ^= seed >> 27;
        seed.wrapping_mul(0x2545_F491_4F6C_DD1D)
    };
    let mut decoded = 0;
    for round in 0..3000 {
        let mut b = good.clone();
        match round % 3 {
            // Random bytes of random length.
            0 => {
                b = (0..next() % 400).map(|_| next() as u8).collect();
            }
            // A few flipped bytes anywhere, then cut.
            1 => {
                for _ in 0..1 + next() % 4 {
                    let i = (next() as usize) % b.len();
                    b[i] ^= next() as u8 | 1;
                }
                b.truncate((next() as usize) % (good.len() + 1));
            }
            // A corrupted body behind a header that matches it: the decoder itself is attacked.
            _ => {
                let body = &mut b[at.body..];
                for _ in 0..1 + next() % 6 {
                    let i = (next() as usize) % body.len();
                    body[i] = next() as u8;
                }
                let sum = checksum(&b[at.body..]);
                b[at.sum..at.body].copy_from_slice(&sum.to_le_bytes());
            }
        }
        let (status, state) = fmu.deserialize(&b);
        if status == Status::Ok {
            // A change the decoder cannot tell (a value byte): a valid state of this FMU.
            decoded += 1;
            assert_eq!(fmu.free_state(state), Status::Ok);
        }
    }
    assert!(
        decoded < 1000,
        "most corruptions are refused ({decoded} decoded)"
    );
    assert!(
        !fmu.messages()
            .iter()
            .any(|m| m.text.contains("internal error")),
        "no panic"
    );
    assert_eq!(fmu.do_step(0.5, 0.02), Status::Ok);
}

#[test]
fn an_in_memory_state_of_another_unit_or_interface_is_refused_before_it_is_read() {
    let cs = stepped_oscillator(CO_SIMULATION);
    let me = stepped_oscillator(MODEL_EXCHANGE);
    let sampler = Fmu::<Sampler>::new(CO_SIMULATION);
    sampler.init();

    let from_me = me.get_state();
    cs.clear();
    assert_eq!(cs.set_state(from_me), Status::Error);
    assert!(
        cs.last()
            .contains("taken by a Model Exchange instance; this instance is Co-Simulation"),
        "{}",
        cs.last()
    );
    assert_eq!(cs.do_step(0.5, 0.02), Status::Ok, "still in stepComplete");

    let from_sampler = sampler.get_state();
    for (status, what) in [
        (cs.set_state(from_sampler), "set"),
        (cs.free_state(from_sampler), "free"),
        (
            unsafe { api::serialized_fmu_state_size::<Oscillator>(cs.c, from_sampler, &mut 0) },
            "size",
        ),
    ] {
        assert_eq!(status, Status::Error, "{what}");
        assert!(
            cs.last().contains("taken by another FMU (GUID hash"),
            "{}",
            cs.last()
        );
    }
    // fmi2GetFMUstate does not overwrite a state that is not its own either.
    let mut target: FmuState = from_sampler;
    assert_eq!(
        unsafe { api::get_fmu_state::<Oscillator>(cs.c, &mut target) },
        Status::Error
    );
    // Memory that is no state at all.
    let mut junk = Box::new([0u64; 16]);
    let junk_ptr = junk.as_mut_ptr() as FmuState;
    assert_eq!(cs.set_state(junk_ptr), Status::Error);
    assert!(
        cs.last().contains("not a state of a vtol-fmu unit"),
        "{}",
        cs.last()
    );
    assert_eq!(cs.set_state(std::ptr::null_mut()), Status::Error);

    // Their own instances take them back and free them.
    assert_eq!(sampler.set_state(from_sampler), Status::Ok);
    assert_eq!(sampler.get(sampler::TAKEN), 1.0);
    assert_eq!(sampler.free_state(from_sampler), Status::Ok);
    assert_eq!(me.set_state(from_me), Status::Ok);
    assert_eq!(me.free_state(from_me), Status::Ok);
}
