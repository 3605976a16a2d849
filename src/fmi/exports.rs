//! The exported FMI 2.0 functions: fmu-kit's, for the tire. Each goes through the kit's one guard
//! (NULL and call-sequence checks, `catch_unwind`, logging) and is pinned against its
//! `fmi2XxxTYPE` from fmi-sys.

fmu_kit::export_fmi2!(crate::fmi::TireModel);
