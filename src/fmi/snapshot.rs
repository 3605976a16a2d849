//! FMU states: in-memory snapshots and their serialized form.
//!
//! Serialized layout (little endian): magic `REFTIRE\0` (8 bytes), format version (u32), payload
//! length (u64), CRC-32 of the payload (u32), then the payload: JSON of [`Payload`], which carries
//! the GUID of the FMU that wrote it.

use super::instance::{FmiState, Model};
use crate::physics::{DynamicState, Inputs, PropagatorKind, RefTire, TireParameters};
use serde::{Deserialize, Serialize};

const MAGIC: &[u8; 8] = b"REFTIRE\0";
const FORMAT_VERSION: u32 = 1;
const HEADER_LEN: usize = 8 + 4 + 8 + 4;

#[derive(Serialize, Deserialize)]
struct Payload {
    guid: String,
    state: FmiState,
    params: TireParameters,
    propagator: PropagatorKind,
    init_equilibrium: bool,
    inputs: Inputs,
    input_rates: Inputs,
    start_time: f64,
    warned_supercritical: bool,
    tire: Option<DynamicState>,
}

pub fn serialize(model: &Model, guid: &str) -> Result<Vec<u8>, String> {
    let payload = Payload {
        guid: guid.to_owned(),
        state: model.state,
        params: model.params,
        propagator: model.propagator,
        init_equilibrium: model.init_equilibrium,
        inputs: model.inputs,
        input_rates: model.input_rates,
        start_time: model.start_time,
        warned_supercritical: model.warned_supercritical,
        tire: model.tire.as_ref().map(RefTire::dynamic_state),
    };
    let json = serde_json::to_vec(&payload).map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
    let mut bytes = Vec::with_capacity(HEADER_LEN + json.len());
    bytes.extend_from_slice(MAGIC);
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

/// Checks the envelope and the content, and rebuilds the model. Foreign, truncated or corrupted
/// bytes are refused with a message saying which check failed.
pub fn deserialize(bytes: &[u8], guid: &str) -> Result<Model, String> {
    if bytes.len() < HEADER_LEN || &bytes[..8] != MAGIC {
        return Err(format!("serialized state of {} bytes is not a ref-tire FMU state", bytes.len()));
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
    let p: Payload = serde_json::from_slice(payload).map_err(|e| format!("serialized state is malformed: {e}"))?;
    if p.guid != guid {
        return Err(format!("serialized state comes from another FMU (GUID {}; this FMU is {guid})", p.guid));
    }
    p.params.validate().map_err(|e| format!("serialized state has an invalid parameter: {e}"))?;
    let tire = match &p.tire {
        Some(dynamic) => {
            let mut tire = RefTire::new(p.params, p.propagator).map_err(|e| e.to_string())?;
            // This also rebuilds the modal models for the state's ring speed.
            tire.set_dynamic_state(dynamic).map_err(|e| format!("serialized state: {e}"))?;
            Some(tire)
        }
        None => None,
    };
    let model = Model {
        state: p.state,
        params: p.params,
        propagator: p.propagator,
        init_equilibrium: p.init_equilibrium,
        inputs: p.inputs,
        input_rates: p.input_rates,
        start_time: p.start_time,
        tire,
        warned_supercritical: p.warned_supercritical,
    };
    let finite = model.inputs.named().iter().chain(model.input_rates.named().iter()).all(|(_, v)| v.is_finite())
        && model.start_time.is_finite();
    if !finite {
        return Err("serialized state holds a non-finite value".into());
    }
    let consistent = match model.state {
        FmiState::Instantiated | FmiState::InitializationMode => model.tire.is_none(),
        FmiState::StepComplete | FmiState::Terminated => model.tire.is_some(),
        // fmi2GetFMUstate is allowed in state error, which may come before or after initialization.
        FmiState::Error => true,
    };
    if !consistent {
        return Err("serialized state is inconsistent: initialization state and model do not match".into());
    }
    Ok(model)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stepped_model() -> Model {
        let mut model = Model::new();
        let mut tire = RefTire::new(model.params, model.propagator).unwrap();
        tire.set_inputs(model.inputs).unwrap();
        for _ in 0..10 {
            tire.step(1e-4).unwrap();
        }
        model.tire = Some(tire);
        model.state = FmiState::StepComplete;
        model
    }

    #[test]
    fn round_trip_is_bitwise() {
        let model = stepped_model();
        let bytes = serialize(&model, "{g}").unwrap();
        let back = deserialize(&bytes, "{g}").unwrap();
        assert_eq!(back.tire.unwrap().dynamic_state(), model.tire.unwrap().dynamic_state());
    }

    #[test]
    fn every_corruption_is_refused() {
        let bytes = serialize(&stepped_model(), "{g}").unwrap();
        assert!(deserialize(&bytes[..bytes.len() - 1], "{g}").unwrap_err().contains("truncated"));
        assert!(deserialize(&bytes, "{other}").unwrap_err().contains("another FMU"));
        assert!(deserialize(b"garbage", "{g}").is_err());
        for at in [0, 9, 13, HEADER_LEN + 5, bytes.len() - 2] {
            let mut flipped = bytes.clone();
            flipped[at] ^= 0x10;
            assert!(deserialize(&flipped, "{g}").is_err(), "bit flip at {at} accepted");
        }
    }
}
