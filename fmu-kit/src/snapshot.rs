//! The serialized form of an FMU state.
//!
//! Layout (little endian): the model's magic ([`ModelInfo::state_magic`](crate::ModelInfo), 8
//! bytes), format version (u32), payload length (u64), CRC-32 of the payload (u32), then the
//! payload: JSON of an object with the GUID of the FMU that wrote it, the FMI state, and the
//! fields of the model's [`FmuModel::Snapshot`].

use crate::model::FmuModel;
use crate::state::FmiState;
use serde::{Deserialize, Serialize};

const FORMAT_VERSION: u32 = 1;
/// Length of the header before the payload.
pub const HEADER_LEN: usize = 8 + 4 + 8 + 4;

#[derive(Serialize, Deserialize)]
struct Envelope<S> {
    guid: String,
    state: FmiState,
    #[serde(flatten)]
    model: S,
}

/// The bytes of an FMU state of `model` in `state`, written by the FMU with `guid`.
pub fn serialize<M: FmuModel>(state: FmiState, model: &M, guid: &str) -> Result<Vec<u8>, String> {
    let envelope = Envelope { guid: guid.to_owned(), state, model: model.snapshot() };
    let json = serde_json::to_vec(&envelope).map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
    let mut bytes = Vec::with_capacity(HEADER_LEN + json.len());
    bytes.extend_from_slice(&M::INFO.state_magic);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(json.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&crc32fast::hash(&json).to_le_bytes());
    bytes.extend_from_slice(&json);
    Ok(bytes)
}

fn field<const N: usize>(bytes: &[u8], at: usize) -> [u8; N] {
    let mut out = [0u8; N];
    out.copy_from_slice(&bytes[at..at + N]);
    out
}

/// Checks the envelope and the GUID, and has `current` (the instance's model) rebuild the model
/// ([`FmuModel::restore`]). Foreign, truncated or corrupted bytes are refused with a message
/// saying which check failed.
pub fn deserialize<M: FmuModel>(bytes: &[u8], guid: &str, current: &M) -> Result<(FmiState, M), String> {
    if bytes.len() < HEADER_LEN || bytes[..8] != M::INFO.state_magic {
        return Err(format!("serialized state of {} bytes is not a {} FMU state", bytes.len(), M::INFO.package));
    }
    let version = u32::from_le_bytes(field(bytes, 8));
    if version != FORMAT_VERSION {
        return Err(format!("serialized state has format version {version}; this FMU reads version {FORMAT_VERSION}"));
    }
    let length = u64::from_le_bytes(field(bytes, 12));
    let payload = &bytes[HEADER_LEN..];
    if length != payload.len() as u64 {
        return Err(format!(
            "serialized state is truncated or padded: {} payload bytes, header says {length}",
            payload.len()
        ));
    }
    if crc32fast::hash(payload) != u32::from_le_bytes(field(bytes, 20)) {
        return Err("serialized state is corrupted: checksum mismatch".into());
    }
    let e: Envelope<M::Snapshot> =
        serde_json::from_slice(payload).map_err(|e| format!("serialized state is malformed: {e}"))?;
    if e.guid != guid {
        return Err(format!("serialized state comes from another FMU (GUID {}; this FMU is {guid})", e.guid));
    }
    Ok((e.state, current.restore(e.state, e.model)?))
}
