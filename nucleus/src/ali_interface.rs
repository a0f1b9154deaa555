//! The Interface portion at run time (seed T2): the parameters a tabula declares (its legion
//! folder's `Name.interface`, the record's Interface) become the values `ALI_GetTabulaParam*` reads.
//!
//! When a tabula is instanced, each declared parameter takes the value the instancing tabula set
//! (`ALI_SetTabulaParam*` with the `UM_PARAM_<legion>_<Name>_<param>` id of the legion header),
//! checked against its type and range, or else its declared default. A value out of range, of the
//! wrong type, or for an id the target does not declare is refused with the parameter's name: a trap
//! of the instancing call. Ids below [`PARAM_ID_BASE`] (the seed's shared `UM_VB_MESS_*`) pass
//! unchecked, as before Interfaces existed. Text and vec3 parameters are listed by `tabularium
//! show` but cannot be set or read from Carmina.

use tabularium::record::ParamValue as Declared;
use tabularium::tabula::{PARAM_ID_BASE, Tabula};

use crate::ali::{ParamValue, Params};

/// `params` (set by the instancing tabula) completed and checked against `tabula`'s Interface.
pub(crate) fn interface_params(tabula: &Tabula, mut params: Params) -> Result<Params, String> {
    let declared = tabula.interface.len() as u32;
    if let Some(id) = params
        .keys()
        .find(|&&id| id >= PARAM_ID_BASE && id - PARAM_ID_BASE >= declared)
    {
        return Err(format!(
            "{} declares no parameter with id {id} (it has {declared})",
            tabula.qualified_name()
        ));
    }
    for (k, p) in tabula.interface.iter().enumerate() {
        let id = PARAM_ID_BASE + k as u32;
        let what = || format!("parameter `{}` of {}", p.name, tabula.qualified_name());
        let value = match (params.get(&id).copied(), &p.default) {
            (None, Declared::Float(f)) => ParamValue::Float(*f),
            (None, Declared::Int(i)) => ParamValue::Int(*i),
            (None, Declared::Bool(b)) => ParamValue::Int(i64::from(*b)),
            (None, Declared::Tabula(s)) => ParamValue::Int(s.0 as i64),
            (None, Declared::Text(_) | Declared::Vec3(_)) => continue,
            (Some(v), Declared::Float(_)) => ParamValue::Float(match v {
                ParamValue::Float(f) => f,
                ParamValue::Int(i) => i as f64,
            }),
            (Some(v), Declared::Int(_) | Declared::Tabula(_)) => match v {
                ParamValue::Int(i) => ParamValue::Int(i),
                ParamValue::Float(f) if f.fract() == 0.0 && f.abs() < 9e15 => {
                    ParamValue::Int(f as i64)
                }
                ParamValue::Float(f) => {
                    return Err(format!("{}: {f} is not a whole number", what()));
                }
            },
            (Some(v), Declared::Bool(_)) => match v {
                ParamValue::Int(i @ 0..=1) => ParamValue::Int(i),
                ParamValue::Float(f) if f == 0.0 || f == 1.0 => ParamValue::Int(f as i64),
                _ => return Err(format!("{}: a bool is 0 or 1", what())),
            },
            (Some(_), Declared::Text(_) | Declared::Vec3(_)) => {
                return Err(format!(
                    "{}: a {} parameter cannot be set from Carmina",
                    what(),
                    p.default.type_name()
                ));
            }
        };
        if let Some((lo, hi)) = p.range {
            let x = match value {
                ParamValue::Float(f) => f,
                ParamValue::Int(i) => i as f64,
            };
            if !(lo..=hi).contains(&x) {
                return Err(format!(
                    "{} = {x} is outside its range [{lo}, {hi}]",
                    what()
                ));
            }
        }
        params.insert(id, value);
    }
    Ok(params)
}
