//! `--set KEY=VALUE` overrides of the raw table (rules in the module docs
//! of [`crate::case`]).

use super::*;

// ---------------------------------------------------------------- overrides

/// Overrides that choose a model (or replace a boundary table) go first,
/// so that parameter overrides survive a model change.
pub(super) fn is_model_override(key: &str) -> bool {
    let segs = segments(key);
    let segs: Vec<&str> = segs.iter().map(String::as_str).collect();
    match segs.as_slice() {
        ["boundary"] | ["boundary", _] => true,
        ["boundary", _, last] | [terms::TERMS_KEY, _, last] => *last == "model",
        _ => false,
    }
}

pub(super) fn apply_overrides(
    raw: &mut Table,
    overrides: &[(String, String)],
) -> Result<(), CaseError> {
    let mut ordered: Vec<&(String, String)> = overrides.iter().collect();
    ordered.sort_by_key(|(k, _)| !is_model_override(k));
    for (key, value) in ordered {
        set_key(raw, key, parse_value(value))?;
    }
    Ok(())
}

/// An override's VALUE: a TOML value, else a Rust `f64`, else a string.
pub(super) fn parse_value(text: &str) -> Value {
    let text = text.trim();
    if let Ok(v) = text.parse::<Value>() {
        return v;
    }
    if let Ok(f) = text.parse::<f64>() {
        return Value::Float(f);
    }
    Value::String(text.to_string())
}

pub(super) fn split_key(key: &str) -> Result<Vec<&str>, CaseError> {
    let segs: Vec<&str> = key.split('.').map(str::trim).collect();
    if segs.iter().any(|s| s.is_empty()) {
        return Err(CaseError::Parse {
            message: format!(
                "invalid override key `{}`: expected a dotted path of non-empty segments, e.g. `boundary.top.r`",
                one_line(key)
            ),
        });
    }
    Ok(segs)
}

/// A key's segments, with `name[i]` split into `name` and `i` (so
/// `terms[0].k_star` and `terms.0.k_star` are the same path). Segments are
/// trimmed; validity is [`split_key`]'s.
fn segments(key: &str) -> Vec<String> {
    let mut out = Vec::new();
    for seg in key.split('.').map(str::trim) {
        match seg.strip_suffix(']').and_then(|s| s.rsplit_once('[')) {
            Some((name, index)) if !name.is_empty() && is_index(index) => {
                out.push(name.trim().to_string());
                out.push(index.to_string());
            }
            _ => out.push(seg.to_string()),
        }
    }
    out
}

/// An array index segment: ASCII digits only.
fn is_index(seg: &str) -> bool {
    !seg.is_empty() && seg.bytes().all(|b| b.is_ascii_digit())
}

/// The full path of `segs` for messages: `terms[0].k_star`.
fn path_of(segs: &[String]) -> FieldPath {
    segs.iter().fold(FieldPath::root(), |p, s| {
        if is_index(s) && !p.segments().is_empty() {
            p.index(s.parse().unwrap_or(usize::MAX))
        } else {
            p.key(s)
        }
    })
}

pub(super) fn set_key(raw: &mut Table, key: &str, value: Value) -> Result<(), CaseError> {
    split_key(key)?;
    let segs = segments(key);
    if segs.is_empty() {
        return Err(CaseError::Parse {
            message: format!("invalid override key `{}`", one_line(key)),
        });
    }
    // The slip model whose parameters `fluid.slip_params.*` are.
    let slip = raw
        .get("fluid")
        .and_then(|f| f.get("slip"))
        .and_then(Value::as_str)
        .map(str::to_string);
    set_in_table(raw, &segs, 0, value, slip.as_deref())
}

/// Sets `segs[at..]` inside `table`, which sits at `segs[..at]`.
fn set_in_table(
    table: &mut Table,
    segs: &[String],
    at: usize,
    value: Value,
    slip: Option<&str>,
) -> Result<(), CaseError> {
    let seg = &segs[at];
    if at + 1 == segs.len() {
        drop_alternatives(table, &segs[..at], seg, &value, slip);
        table.insert(seg.clone(), value);
        return Ok(());
    }
    let next_is_index = is_index(&segs[at + 1]);
    let entry = table.entry(seg.clone()).or_insert_with(|| {
        if next_is_index {
            Value::Array(Vec::new())
        } else {
            Value::Table(Table::new())
        }
    });
    match entry {
        Value::Array(items) if next_is_index => set_in_array(items, segs, at + 1, value, slip),
        Value::Table(t) => set_in_table(t, segs, at + 1, value, slip),
        other => Err(not_a_container(other, segs, at)),
    }
}

/// Sets `segs[at..]` inside an array of tables; `segs[at]` is the index. An
/// index equal to the length appends a new table.
fn set_in_array(
    items: &mut Vec<Value>,
    segs: &[String],
    at: usize,
    value: Value,
    slip: Option<&str>,
) -> Result<(), CaseError> {
    let len = items.len();
    let index = segs[at].parse::<usize>().ok().filter(|i| *i <= len);
    let Some(index) = index else {
        return Err(CaseError::Invalid {
            key: path_of(&segs[..=at]).to_string(),
            message: format!(
                "index out of range: the array has {len} table(s); give an index in [0, {len}] \
                 ({len} appends a table)"
            ),
        });
    };
    if index == len {
        items.push(Value::Table(Table::new()));
    }
    if at + 1 == segs.len() {
        items[index] = value;
        return Ok(());
    }
    match &mut items[index] {
        Value::Table(t) => set_in_table(t, segs, at + 1, value, slip),
        other => Err(not_a_container(other, segs, at)),
    }
}

fn not_a_container(found: &Value, segs: &[String], at: usize) -> CaseError {
    CaseError::Invalid {
        key: path_of(&segs[..=at]).to_string(),
        message: format!(
            "is {}, not a table; cannot set `{}`",
            article(found),
            path_of(segs)
        ),
    }
}

/// The registry's [`Alternatives`](pipedyn_params::Alternatives) of the
/// model whose parameter table sits at `parents`, if it is one.
fn alternatives_at(
    table: &Table,
    parents: &[String],
    slip: Option<&str>,
) -> Option<&'static [pipedyn_params::Alternatives]> {
    let parents: Vec<&str> = parents.iter().map(String::as_str).collect();
    let model = || table.get("model").and_then(Value::as_str);
    match parents.as_slice() {
        ["boundary", "top" | "bottom"] => Some(pipedyn_eigen::boundary_alternatives(model()?)),
        [terms::TERMS_KEY, _] => Some(pipedyn_transform::term_alternatives(model()?)),
        ["fluid", "slip_params"] => Some(pipedyn_flow::slip_alternatives(slip?)),
        _ => None,
    }
}

/// Before `key` is set in `table` (at `parents`): drop what it replaces.
/// One form of the flow replaces the others; a parameter replaces the other
/// forms its model declares; a different `model` replaces every parameter.
fn drop_alternatives(
    table: &mut Table,
    parents: &[String],
    key: &str,
    value: &Value,
    slip: Option<&str>,
) {
    if let [fluid] = parents
        && fluid == "fluid"
        && let Some(form) = FLOW_FORMS.iter().find(|form| form.contains(&key))
    {
        table.retain(|k, _| {
            let k: &str = k;
            form.contains(&k) || !FLOW_FORMS.iter().any(|f| f.contains(&k))
        });
    }
    let is_model_table = matches!(
        parents
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>()
            .as_slice(),
        ["boundary", "top" | "bottom"] | [terms::TERMS_KEY, _]
    );
    if is_model_table && key == "model" {
        if table.get("model") != Some(value) {
            table.retain(|k, _| k == "model");
        }
        return;
    }
    if let Some(alternatives) = alternatives_at(table, parents, slip) {
        let rivals = pipedyn_params::rivals(alternatives, key);
        table.retain(|k, _| !rivals.contains(&k));
    }
}

/// Whether overriding `a` replaces or removes what `b` sets (or the other
/// way round), on `raw`: the same key, one inside the other, a `model` and
/// its parameters, or two forms of one parameter that the model declares
/// as alternatives. Parameter maps refuse such axis pairs.
pub(crate) fn overrides_conflict(raw: &Table, a: &str, b: &str) -> bool {
    let (a, b) = (segments(a), segments(b));
    displaces(raw, &a, &b) || displaces(raw, &b, &a)
}

fn displaces(raw: &Table, a: &[String], b: &[String]) -> bool {
    if b.starts_with(a) {
        return true;
    }
    let (Some((ka, pa)), Some((kb, pb))) = (a.split_last(), b.split_last()) else {
        return false;
    };
    let model_table = |p: &[String]| {
        matches!(
            p.iter().map(String::as_str).collect::<Vec<_>>().as_slice(),
            ["boundary", _] | [terms::TERMS_KEY, _]
        )
    };
    if ka == "model" && model_table(pa) && b.starts_with(pa) {
        return true;
    }
    if pa != pb {
        return false;
    }
    let slip = raw
        .get("fluid")
        .and_then(|f| f.get("slip"))
        .and_then(Value::as_str);
    let empty = Table::new();
    let table = table_at(raw, pa).unwrap_or(&empty);
    let alternatives = alternatives_at(table, pa, slip);
    alternatives.is_some_and(|alts| pipedyn_params::rivals(alts, ka).contains(&kb.as_str()))
}

/// The table at `path` in `raw` (through arrays by index), if there is one.
fn table_at<'a>(raw: &'a Table, path: &[String]) -> Option<&'a Table> {
    let Some((first, rest)) = path.split_first() else {
        return Some(raw);
    };
    let mut value = raw.get(first)?;
    for seg in rest {
        value = match value {
            Value::Table(t) => t.get(seg)?,
            Value::Array(items) => items.get(seg.parse::<usize>().ok()?)?,
            _ => return None,
        };
    }
    value.as_table()
}

/// Whether an override key sets something inside `[solver]` (`solver.modes`,
/// ` solver . points`), as [`split_key`] reads it; `solver` alone replaces
/// the whole table and is not one.
pub(super) fn is_solver_key(key: &str) -> bool {
    split_key(key).is_ok_and(|segs| segs.len() >= 2 && segs[0] == "solver")
}
