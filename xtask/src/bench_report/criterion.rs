//! Criterion's results on disk, and the bench ids the report expects.

use super::*;

pub(super) struct BenchResult {
    pub(super) median_ns: f64,
    pub(super) modified: Option<SystemTime>,
}

/// Every `<dir>/**/new/benchmark.json` with its `estimates.json`, by
/// criterion's full id (`truncation/qep_solve/10`).
pub(super) fn read_criterion(dir: &Path) -> Result<BTreeMap<String, BenchResult>, String> {
    let mut out = BTreeMap::new();
    if !dir.exists() {
        return Ok(out);
    }
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = std::fs::read_dir(&d).map_err(|e| format!("{}: {e}", d.display()))?;
        for entry in entries.flatten() {
            let p = entry.path();
            if p.is_dir() {
                if p.file_name().is_some_and(|f| f == "new") {
                    if let Some((id, r)) = read_one(&p) {
                        out.insert(id, r);
                    }
                } else if p.file_name().is_some_and(|f| f != "report") {
                    stack.push(p);
                }
            }
        }
    }
    Ok(out)
}

pub(super) fn read_one(new_dir: &Path) -> Option<(String, BenchResult)> {
    let bench: Value =
        serde_json::from_str(&std::fs::read_to_string(new_dir.join("benchmark.json")).ok()?)
            .ok()?;
    let est_path = new_dir.join("estimates.json");
    let est: Value = serde_json::from_str(&std::fs::read_to_string(&est_path).ok()?).ok()?;
    let id = bench.get("full_id")?.as_str()?.to_string();
    let median_ns = est.get("median")?.get("point_estimate")?.as_f64()?;
    let modified = std::fs::metadata(&est_path).and_then(|m| m.modified()).ok();
    Some((
        id,
        BenchResult {
            median_ns,
            modified,
        },
    ))
}

pub(super) fn expected_ids() -> Vec<String> {
    let mut ids: Vec<String> = ORDERS
        .iter()
        .flat_map(|n| {
            STAGES
                .iter()
                .map(move |(s, _)| format!("truncation/{s}/{n}"))
        })
        .collect();
    ids.extend(
        [
            "tables/table1",
            "tables/table2",
            "tables/table5",
            "sweep/sweep_1500/10",
            "sweep/sweep_1500_serial/10",
            "sweep/spin/1",
            "sweep/spin/2",
            "sweep/map_50x50/1",
            "sweep/map_50x50/2",
        ]
        .map(String::from),
    );
    ids
}
