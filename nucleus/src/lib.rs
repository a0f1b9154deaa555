//! Nucleus: tabula instances driven by Ermes messages, run in Psaltria
