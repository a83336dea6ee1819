//! FMU states (ARCHITECTURE.md §4.11): the in-memory `fmi2FMUstate` and its serialized form.
//!
//! Both carry the identity of the instance that took them, so that a state of another unit, of
//! another build of this unit, or of the other interface (Model Exchange / Co-Simulation) is
//! refused with a message saying which, before its body is touched.

use crate::instance::{Interface, Snapshot};
use crate::{Description, Error, Unit, clip};
use bincode::Options;
use std::ffi::c_void;

/// The first bytes of every serialized state.
pub const STATE_MAGIC: &[u8; 14] = b"vtol-fmu-state";

/// The layout after [`STATE_MAGIC`]; a state of another format version is refused.
pub const STATE_FORMAT_VERSION: u32 = 1;

/// The 64-bit checksum of a serialized state's body and of the GUID in the in-memory header.
const CRC64: crc::Crc<u64> = crc::Crc::<u64>::new(&crc::CRC_64_XZ);

/// Marks the start of an in-memory state of this layer ("vtolFMUs", little-endian).
const MEMORY_MAGIC: u64 = u64::from_le_bytes(*b"vtolFMUs");

pub fn checksum(bytes: &[u8]) -> u64 {
    CRC64.checksum(bytes)
}

/// The interface as it is written into a state: the `fmi2Type` code.
fn interface_code(interface: Interface) -> u8 {
    match interface {
        Interface::ModelExchange => 0,
        Interface::CoSimulation => 1,
    }
}

fn interface_name(code: u32) -> &'static str {
    match code {
        0 => "Model Exchange",
        1 => "Co-Simulation",
        _ => "unknown-interface",
    }
}

/// At offset 0 of every `fmi2FMUstate` this layer hands out.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StateHeader {
    magic: u64,
    guid_hash: u64,
    interface: u32,
}

impl StateHeader {
    pub fn new(desc: &Description, interface: Interface) -> Self {
        StateHeader {
            magic: MEMORY_MAGIC,
            guid_hash: desc.guid_hash,
            interface: u32::from(interface_code(interface)),
        }
    }

    /// Is this header the identity of `expected`? The error says what differs.
    pub fn check(&self, expected: &StateHeader) -> Result<(), Error> {
        if self.magic != MEMORY_MAGIC {
            return Err(Error::new(
                "the FMUstate is not a state of a vtol-fmu unit (no state header)",
            ));
        }
        if self.guid_hash != expected.guid_hash {
            return Err(Error::new(format!(
                "the FMUstate was taken by another FMU (GUID hash {:016x}; this FMU's is {:016x})",
                self.guid_hash, expected.guid_hash
            )));
        }
        if self.interface != expected.interface {
            return Err(Error::new(format!(
                "the FMUstate was taken by a {} instance; this instance is {}",
                interface_name(self.interface),
                interface_name(expected.interface)
            )));
        }
        Ok(())
    }
}

/// What an `fmi2FMUstate` points to: the identity first, then the snapshot.
#[repr(C)]
pub struct StateBox<U> {
    header: StateHeader,
    pub snapshot: Snapshot<U>,
}

impl<U: Unit> StateBox<U> {
    pub fn new(header: StateHeader, snapshot: Snapshot<U>) -> Self {
        StateBox { header, snapshot }
    }

    /// The state behind a pointer an importer passed in, after its header matched `expected`.
    ///
    /// # Safety
    /// `ptr` must point to at least a [`StateHeader`]'s worth of readable memory (true of every
    /// state any FMU of this layer hands out); its body is read only if the header matches.
    pub unsafe fn from_ptr<'a>(
        ptr: *mut c_void,
        expected: &StateHeader,
    ) -> Result<&'a mut Self, Error> {
        if ptr.is_null() {
            return Err(Error::new("the FMUstate is null"));
        }
        // The header is #[repr(C)] at offset 0 of every StateBox<_>, whatever the unit.
        let header = unsafe { std::ptr::read_unaligned(ptr as *const StateHeader) };
        header.check(expected)?;
        Ok(unsafe { &mut *(ptr as *mut Self) })
    }

    /// Free a state handed out by [`Box::into_raw`], after its header matched.
    ///
    /// # Safety
    /// As [`Self::from_ptr`]; the pointer must not be used afterwards.
    pub unsafe fn free(ptr: *mut c_void, expected: &StateHeader) -> Result<(), Error> {
        let state = unsafe { Self::from_ptr(ptr, expected)? };
        // A second free of the same pointer then fails the magic check (while the memory is
        // not reused).
        state.header.magic = 0;
        drop(unsafe { Box::from_raw(state as *mut Self) });
        Ok(())
    }
}

/// The serialized form: magic, format version, GUID, interface, body length, CRC-64 of the
/// body, then the bincode body.
pub fn serialize<U: Unit>(
    snapshot: &Snapshot<U>,
    guid: &str,
    interface: Interface,
) -> Result<Vec<u8>, Error> {
    let body = bincode::serialize(snapshot)
        .map_err(|e| Error::new(format!("cannot serialize the FMU state: {e}")))?;
    let guid_len =
        u16::try_from(guid.len()).map_err(|_| Error::new("the GUID is longer than 65535 bytes"))?;
    let mut bytes = Vec::with_capacity(header_len(guid.len()) + body.len());
    bytes.extend_from_slice(STATE_MAGIC);
    bytes.extend_from_slice(&STATE_FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&guid_len.to_le_bytes());
    bytes.extend_from_slice(guid.as_bytes());
    bytes.push(interface_code(interface));
    bytes.extend_from_slice(&(body.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&checksum(&body).to_le_bytes());
    bytes.extend_from_slice(&body);
    Ok(bytes)
}

fn header_len(guid_len: usize) -> usize {
    STATE_MAGIC.len() + 4 + 2 + guid_len + 1 + 8 + 8
}

/// Reads the header field by field; every error says which field is wrong.
struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], Error> {
        if self.bytes.len() < n {
            return Err(Error::new(format!(
                "the serialized FMU state ends inside its header (at the {what})"
            )));
        }
        let (head, rest) = self.bytes.split_at(n);
        self.bytes = rest;
        Ok(head)
    }

    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], Error> {
        let mut out = [0; N];
        out.copy_from_slice(self.take(N, what)?);
        Ok(out)
    }
}

/// Check the header against this instance's GUID and interface, then decode the body. Never
/// panics, whatever the bytes.
pub fn deserialize<U: Unit>(
    bytes: &[u8],
    guid: &str,
    interface: Interface,
) -> Result<Snapshot<U>, Error> {
    let mut r = Reader { bytes };
    if r.take(STATE_MAGIC.len(), "magic")? != STATE_MAGIC {
        return Err(Error::new(
            "the bytes are not a serialized vtol-fmu state (no 'vtol-fmu-state' header)",
        ));
    }
    let version = u32::from_le_bytes(r.array("format version")?);
    if version != STATE_FORMAT_VERSION {
        return Err(Error::new(format!(
            "the serialized FMU state has format version {version}; this FMU reads version \
             {STATE_FORMAT_VERSION}"
        )));
    }
    let guid_len = u16::from_le_bytes(r.array("GUID length")?);
    let theirs = r.take(guid_len.into(), "GUID")?;
    if theirs != guid.as_bytes() {
        return Err(Error::new(format!(
            "the serialized FMU state belongs to the FMU with GUID '{}', not to this one ('{guid}')",
            clip(&String::from_utf8_lossy(theirs))
        )));
    }
    let [code] = r.array("interface")?;
    if code != interface_code(interface) {
        return Err(Error::new(format!(
            "the serialized FMU state was taken by a {} instance; this instance is {}",
            interface_name(code.into()),
            interface_name(interface_code(interface).into())
        )));
    }
    let length = u64::from_le_bytes(r.array("body length")?);
    let sum = u64::from_le_bytes(r.array("checksum")?);
    let body = r.bytes;
    if length != body.len() as u64 {
        return Err(Error::new(format!(
            "the serialized FMU state declares a body of {length} bytes, but {} follow its header",
            body.len()
        )));
    }
    if checksum(body) != sum {
        return Err(Error::new(
            "the serialized FMU state fails its checksum (the bytes were changed or truncated)",
        ));
    }
    // Bounded by the body's length, so that no length field inside can ask for more memory.
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_limit(length)
        .reject_trailing_bytes()
        .deserialize(body)
        .map_err(|e| Error::new(format!("cannot decode the serialized FMU state: {e}")))
}
