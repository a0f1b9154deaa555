//! C types of Carmina C (LP64: `int` 32, `long` 64, pointers 64 bits) and struct layouts.

use std::rc::Rc;

/// A C type. Qualifiers (`const`, `volatile`) are accepted and ignored.
#[derive(Debug, Clone, PartialEq)]
pub enum Type {
    /// `void`
    Void,
    /// `bool` / `_Bool`
    Bool,
    /// `signed char`, `char`
    I8,
    /// `unsigned char`
    U8,
    /// `short`
    I16,
    /// `unsigned short`
    U16,
    /// `int`, enums
    I32,
    /// `unsigned int`
    U32,
    /// `long`, `long long`
    I64,
    /// `unsigned long`, `unsigned long long`
    U64,
    /// `float`
    F32,
    /// `double`, `long double`
    F64,
    /// Pointer.
    Ptr(Rc<Type>),
    /// Array with optional length.
    Array(Rc<Type>, Option<u32>),
    /// Function type.
    Func(Rc<FuncSig>),
    /// Struct or union: index into [`TypeTable::structs`].
    Struct(u32),
}

/// A function signature.
#[derive(Debug, Clone, PartialEq)]
pub struct FuncSig {
    /// Return type.
    pub ret: Type,
    /// Parameter types (after array/function decay).
    pub params: Vec<Type>,
    /// Ends with `...`.
    pub variadic: bool,
    /// Declared with `()` (unspecified parameters).
    pub unspecified: bool,
}

/// One struct member.
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    /// Member name.
    pub name: Rc<str>,
    /// Member type.
    pub ty: Type,
    /// Byte offset (of the storage unit, for a bit-field).
    pub offset: u32,
    /// For a bit-field: (shift, width) in bits within its storage unit, an object of `ty`.
    pub bits: Option<(u8, u8)>,
}

/// The start of the name given to an anonymous struct or union member (not an identifier, so
/// no source names it).
pub const ANONYMOUS_MEMBER: &str = "<anonymous member ";

/// One member as declared: `name` is `None` only for an unnamed bit-field.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldDecl {
    /// Member name.
    pub name: Option<Rc<str>>,
    /// Member type.
    pub ty: Type,
    /// Bit-field width.
    pub width: Option<u32>,
}

/// A struct or union definition.
#[derive(Debug, Clone, PartialEq)]
pub struct StructDef {
    /// Tag (or `<anonymous>`).
    pub name: Rc<str>,
    /// `union` rather than `struct`.
    pub is_union: bool,
    /// Members with offsets (valid when `complete`).
    pub fields: Vec<Field>,
    /// Size in bytes.
    pub size: u32,
    /// Alignment.
    pub align: u32,
    /// Whether the body has been seen.
    pub complete: bool,
}

/// Struct definitions of a translation unit.
#[derive(Debug, Clone, Default)]
pub struct TypeTable {
    /// All structs and unions.
    pub structs: Vec<StructDef>,
}

/// Register class of a scalar value in the VM.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// 32-bit integer bits.
    I32,
    /// 64-bit integer bits (also pointers).
    I64,
    /// f32 bits.
    F32,
    /// f64 bits.
    F64,
}

impl Type {
    /// Pointer to `t`.
    pub fn ptr(t: Type) -> Type {
        Type::Ptr(Rc::new(t))
    }
    /// Size in bytes, `None` for incomplete types.
    pub fn size(&self, tt: &TypeTable) -> Option<u32> {
        Some(match self {
            Type::Void | Type::Func(_) => return None,
            Type::Bool | Type::I8 | Type::U8 => 1,
            Type::I16 | Type::U16 => 2,
            Type::I32 | Type::U32 | Type::F32 => 4,
            Type::I64 | Type::U64 | Type::F64 | Type::Ptr(_) => 8,
            Type::Array(e, n) => e.size(tt)?.checked_mul((*n)?)?,
            Type::Struct(id) => {
                let s = tt.structs.get(*id as usize)?;
                if !s.complete {
                    return None;
                }
                s.size
            }
        })
    }
    /// Alignment in bytes.
    pub fn align(&self, tt: &TypeTable) -> u32 {
        match self {
            Type::Array(e, _) => e.align(tt),
            Type::Struct(id) => tt.structs.get(*id as usize).map(|s| s.align).unwrap_or(1),
            t => t.size(tt).unwrap_or(1).clamp(1, 8),
        }
    }
    /// Integer types (incl. bool).
    pub fn is_integer(&self) -> bool {
        matches!(
            self,
            Type::Bool
                | Type::I8
                | Type::U8
                | Type::I16
                | Type::U16
                | Type::I32
                | Type::U32
                | Type::I64
                | Type::U64
        )
    }
    /// `float` or `double`.
    pub fn is_float(&self) -> bool {
        matches!(self, Type::F32 | Type::F64)
    }
    /// Arithmetic types.
    pub fn is_arith(&self) -> bool {
        self.is_integer() || self.is_float()
    }
    /// Scalar types (arithmetic or pointer).
    pub fn is_scalar(&self) -> bool {
        self.is_arith() || matches!(self, Type::Ptr(_))
    }
    /// Pointer type.
    pub fn is_ptr(&self) -> bool {
        matches!(self, Type::Ptr(_))
    }
    /// Signed integer type.
    pub fn is_signed(&self) -> bool {
        matches!(self, Type::I8 | Type::I16 | Type::I32 | Type::I64)
    }
    /// Pointee of a pointer.
    pub fn pointee(&self) -> Option<&Type> {
        match self {
            Type::Ptr(t) => Some(t),
            _ => None,
        }
    }
    /// Integer promotion.
    pub fn promote(&self) -> Type {
        match self {
            Type::Bool | Type::I8 | Type::U8 | Type::I16 | Type::U16 => Type::I32,
            t => t.clone(),
        }
    }
    fn rank(&self) -> u8 {
        match self {
            Type::I32 | Type::U32 => 1,
            Type::I64 | Type::U64 => 2,
            _ => 0,
        }
    }
    /// Usual arithmetic conversions of two arithmetic types.
    pub fn usual(a: &Type, b: &Type) -> Type {
        if *a == Type::F64 || *b == Type::F64 {
            return Type::F64;
        }
        if *a == Type::F32 || *b == Type::F32 {
            return Type::F32;
        }
        let (a, b) = (a.promote(), b.promote());
        if a == b {
            return a;
        }
        if a.is_signed() == b.is_signed() {
            return if a.rank() >= b.rank() { a } else { b };
        }
        let (s, u) = if a.is_signed() { (a, b) } else { (b, a) };
        if u.rank() >= s.rank() {
            u
        } else {
            // signed has higher rank: on LP64 long can hold every unsigned int
            s
        }
    }
    /// VM register class of a scalar type.
    pub fn class(&self) -> Class {
        match self {
            Type::I64 | Type::U64 | Type::Ptr(_) | Type::Array(..) | Type::Func(_) => Class::I64,
            Type::F32 => Class::F32,
            Type::F64 => Class::F64,
            _ => Class::I32,
        }
    }
    /// Human-readable name.
    pub fn name(&self, tt: &TypeTable) -> String {
        match self {
            Type::Void => "void".into(),
            Type::Bool => "bool".into(),
            Type::I8 => "char".into(),
            Type::U8 => "unsigned char".into(),
            Type::I16 => "short".into(),
            Type::U16 => "unsigned short".into(),
            Type::I32 => "int".into(),
            Type::U32 => "unsigned int".into(),
            Type::I64 => "long".into(),
            Type::U64 => "unsigned long".into(),
            Type::F32 => "float".into(),
            Type::F64 => "double".into(),
            Type::Ptr(t) => format!("{}*", t.name(tt)),
            Type::Array(t, Some(n)) => format!("{}[{n}]", t.name(tt)),
            Type::Array(t, None) => format!("{}[]", t.name(tt)),
            Type::Func(s) => {
                let ps: Vec<String> = s.params.iter().map(|p| p.name(tt)).collect();
                format!("{}({})", s.ret.name(tt), ps.join(", "))
            }
            Type::Struct(id) => match tt.structs.get(*id as usize) {
                Some(s) => format!("{} {}", if s.is_union { "union" } else { "struct" }, s.name),
                None => "struct ?".into(),
            },
        }
    }
}

impl TypeTable {
    /// Computes offsets, size and alignment of struct `id` from `fields`.
    ///
    /// Bit-fields (whose layout C leaves to the implementation) are allocated in storage
    /// units of their declared type, as MSVC does: consecutive bit-fields of types of the same
    /// size share a unit, low bits first, while they fit; a bit-field that does not fit, a
    /// bit-field of another size, a zero-width bit-field or an ordinary member closes the unit.
    /// A unit holds nothing but bit-fields.
    /// Member `name` of struct `id`: its own, or one of an anonymous struct or union member's
    /// (at any depth), with its offset from the start of `id`.
    pub fn member(&self, id: u32, name: &str) -> Option<Field> {
        let fields = &self.structs.get(id as usize)?.fields;
        if let Some(f) = fields.iter().find(|f| &*f.name == name) {
            return Some(f.clone());
        }
        fields.iter().find_map(|f| match f.ty {
            Type::Struct(inner) if f.name.starts_with(ANONYMOUS_MEMBER) => {
                let mut m = self.member(inner, name)?;
                m.offset += f.offset;
                Some(m)
            }
            _ => None,
        })
    }

    /// The names member `f` brings into its struct: its own, or an anonymous member's members.
    fn member_names(&self, f: &Field) -> Vec<Rc<str>> {
        match f.ty {
            Type::Struct(inner) if f.name.starts_with(ANONYMOUS_MEMBER) => self
                .structs
                .get(inner as usize)
                .map(|d| d.fields.iter().flat_map(|g| self.member_names(g)).collect())
                .unwrap_or_default(),
            _ => vec![f.name.clone()],
        }
    }

    pub fn complete(&mut self, id: u32, fields: Vec<FieldDecl>) -> Result<(), String> {
        let mut off: u32 = 0;
        let mut align = 1;
        let mut size: u32 = 0;
        let is_union = self.structs.get(id as usize).is_some_and(|s| s.is_union);
        let mut out = Vec::new();
        // The open bit-field unit: (offset, size in bytes, bits used).
        let mut unit: Option<(u32, u32, u32)> = None;
        for FieldDecl { name, ty, width } in fields {
            let Some(sz) = ty.size(self) else {
                return Err(format!(
                    "member `{}` has incomplete type `{}`",
                    name.as_deref().unwrap_or("<unnamed>"),
                    ty.name(self)
                ));
            };
            let a = ty.align(self);
            let place = |off: u32| -> Result<u32, String> {
                if is_union {
                    Ok(0)
                } else {
                    Ok(off.checked_next_multiple_of(a).ok_or("struct too large")?)
                }
            };
            let (o, bits) = match width {
                Some(0) => {
                    unit = None;
                    continue;
                }
                Some(w) => match unit {
                    Some((uo, us, used)) if us == sz && used + w <= sz * 8 && !is_union => {
                        unit = Some((uo, us, used + w));
                        (uo, Some((used as u8, w as u8)))
                    }
                    _ => {
                        let uo = place(off)?;
                        unit = Some((uo, sz, w));
                        (uo, Some((0, w as u8)))
                    }
                },
                None => {
                    unit = None;
                    (place(off)?, None)
                }
            };
            if name.is_some() || bits.is_none() {
                align = align.max(a);
            }
            let end = o.checked_add(sz).ok_or("struct too large")?;
            off = off.max(end);
            size = size.max(end);
            if let Some(name) = name {
                out.push(Field {
                    name,
                    ty,
                    offset: o,
                    bits,
                });
            }
        }
        let size = size
            .checked_next_multiple_of(align)
            .ok_or("struct too large")?;
        // The members of anonymous members are the struct's own: no name twice.
        let mut names = std::collections::HashSet::new();
        for f in &out {
            for n in self.member_names(f) {
                if !names.insert(n.clone()) {
                    return Err(format!("duplicate member `{n}`"));
                }
            }
        }
        if let Some(s) = self.structs.get_mut(id as usize) {
            s.fields = out;
            s.size = size.max(if s.fields.is_empty() { 1 } else { 0 });
            s.align = align;
            s.complete = true;
        }
        Ok(())
    }
}
