//! All-or-nothing output files.
//!
//! Every output of a run is first written in full to a temporary file in its
//! target directory ([`Outputs::stage`], a `tempfile::NamedTempFile`), and
//! only when every one of them is written and synced are they renamed over
//! their targets ([`Outputs::commit`]). Any failure before that, or a
//! dropped [`Outputs`], removes every temporary file, so a failed run leaves
//! no output behind. A SIGINT or SIGTERM removes them too
//! ([`remove_all_staged`], called by the signal watcher in `runtime`).
//!
//! [`Outputs::commit`] does not rename yet: it hands the staged files to
//! the run's pending list, and `main` renames them ([`commit_pending`])
//! only after the command succeeded and standard output was written in
//! full, or drops them ([`discard_pending`]) when anything failed
//! (`sweep --out s.csv > /dev/full` leaves no `s.csv`, issue 24 class 5).
//! A closed stdout (`| head -1`) is not a failure and keeps the files.
//!
//! The renames are the only step that is not all-or-nothing across several
//! files: each rename is atomic, but a rename failing after another one
//! succeeded (a directory made read-only in that instant) leaves the files
//! already renamed. Renames within one directory practically never fail
//! once the temporary file exists there.
//!
//! Temporary names are `.pipedyn-<h>-<pid>-<random>.tmp`: `<h>` is a 64-bit
//! FNV-1a hash of the target's file name in hex (so the name never exceeds
//! the 255-byte limit, whatever the target's length), `<pid>` the writer's
//! process id and `<random>` unpredictable. A temporary file that a SIGKILL
//! left behind is removed the next time the same target is checked or
//! written: one with the same `<h>` whose process is gone (no `/proc/<pid>`;
//! where `/proc` does not exist, one older than an hour).

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, SystemTime};

use tempfile::NamedTempFile;

use crate::common::CliError;
use crate::stdio::join_lines;

/// Temporary files of this process not yet renamed or removed, for the
/// signal watcher. Held for the whole of [`Outputs::commit`] so that a
/// signal is handled either before any rename or after all of them.
static STAGED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Longest file name (bytes) that Linux and most file systems accept.
pub const NAME_MAX: usize = 255;

/// Temporary files left by killed writers are removed when older than this
/// where `/proc` cannot tell whether their process still runs.
const STALE_AGE: Duration = Duration::from_secs(3600);

const PREFIX: &str = ".pipedyn-";

/// FNV-1a, 64 bit: a stable hash (unlike `DefaultHasher`, the same in every
/// build), so that any later run recognises the temporary files of a target.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// `.pipedyn-<h>-`: the prefix of every temporary file for `target`.
fn target_prefix(target: &Path) -> String {
    let name = target
        .file_name()
        .map(|n| n.as_encoded_bytes())
        .unwrap_or(b"");
    format!("{PREFIX}{:016x}-", fnv1a(name))
}

/// The directory a file path lives in (`.` for a bare name).
pub fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

fn process_is_gone(pid: u32) -> Option<bool> {
    let proc = Path::new("/proc");
    proc.join("self")
        .exists()
        .then(|| !proc.join(pid.to_string()).exists())
}

/// Removes the temporary files of `target` whose writer is gone (see the
/// module docs). Errors are ignored: this is housekeeping.
pub fn sweep_stale(target: &Path) {
    let dir = parent_dir(target);
    let prefix = target_prefix(target);
    let Ok(entries) = fs::read_dir(&dir) else {
        return;
    };
    let me = std::process::id();
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(rest) = name.to_str().and_then(|n| n.strip_prefix(&prefix)) else {
            continue;
        };
        let Some(pid) = rest.split('-').next().and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        if pid == me {
            continue;
        }
        let stale = match process_is_gone(pid) {
            Some(gone) => gone,
            None => entry
                .metadata()
                .and_then(|m| m.modified())
                .ok()
                .and_then(|t| SystemTime::now().duration_since(t).ok())
                .is_some_and(|age| age > STALE_AGE),
        };
        if stale {
            let _ = fs::remove_file(entry.path());
        }
    }
}

/// A new, empty temporary file for `target`, in its directory. Created
/// with mode 0666 less the umask, like any new file (tempfile's default,
/// 0600, would make the outputs private once renamed).
fn temp_for(target: &Path) -> std::io::Result<NamedTempFile> {
    let mut builder = tempfile::Builder::new();
    let prefix = format!("{}{}-", target_prefix(target), std::process::id());
    builder.prefix(&prefix).suffix(".tmp").rand_bytes(10);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        builder.permissions(fs::Permissions::from_mode(0o666));
    }
    builder.tempfile_in(parent_dir(target))
}

/// The system's reason, without the temporary file's name that tempfile
/// appends (`… at path "/dir/.pipedyn-…"`): the user named the target.
fn io_message(e: &std::io::Error) -> String {
    let text = e.to_string();
    let reason = text.split(" at path \"").next().unwrap_or(&text);
    join_lines(reason)
}

/// Checks before any work that `target` can be written: its name fits the
/// file-name limit and a temporary file can be created (and is removed
/// again) in its directory. Also sweeps stale temporary files of `target`.
pub fn probe_writable(flag: &str, target: &Path) -> Result<(), CliError> {
    let name_len = target.file_name().map_or(0, |n| n.as_encoded_bytes().len());
    if name_len > NAME_MAX {
        return Err(CliError::Input(format!(
            "{flag}: the file name is {name_len} bytes long; the limit is {NAME_MAX} bytes"
        )));
    }
    sweep_stale(target);
    temp_for(target).map(drop).map_err(|e| {
        CliError::Input(format!(
            "{flag} `{}`: cannot write in directory `{}`: {}",
            target.display(),
            parent_dir(target).display(),
            io_message(&e)
        ))
    })
}

struct Staged {
    temp: NamedTempFile,
    target: PathBuf,
}

/// The output files of one run, written to temporary files and renamed
/// together at the end (see the module docs).
#[derive(Default)]
pub struct Outputs {
    staged: Vec<Staged>,
}

impl Outputs {
    /// No files yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Writes `bytes` in full to a temporary file beside `target` (synced
    /// to disk). Nothing replaces `target` before [`Outputs::commit`].
    pub fn stage(&mut self, target: &Path, bytes: &[u8]) -> Result<(), CliError> {
        self.stage_with(target, |w| w.write_all(bytes))
    }

    /// [`Outputs::stage`] with the bytes that `write` writes (through a
    /// buffer), so that a large output (a field of 1e8 rows) never exists
    /// in memory whole (issue 24, class 3).
    pub fn stage_with(
        &mut self,
        target: &Path,
        write: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
    ) -> Result<(), CliError> {
        let fail = |e: std::io::Error| {
            CliError::Compute(format!(
                "cannot write `{}`: {}",
                target.display(),
                io_message(&e)
            ))
        };
        sweep_stale(target);
        let mut temp = temp_for(target).map_err(fail)?;
        register(temp.path());
        let written = {
            let mut w = std::io::BufWriter::with_capacity(1 << 16, temp.as_file_mut());
            write(&mut w).and_then(|()| w.flush())
        }
        .and_then(|()| temp.as_file().sync_all());
        // Kept even on failure, so that its removal goes through `Drop`.
        self.staged.push(Staged {
            temp,
            target: target.to_path_buf(),
        });
        written.map_err(fail)
    }

    /// Hands every staged file to the run's pending list: they are renamed
    /// over their targets, in the order staged, only when the whole run
    /// succeeded ([`commit_pending`], called by `main`), and removed
    /// otherwise ([`discard_pending`]).
    pub fn commit(mut self) -> Result<(), CliError> {
        test_pause();
        let staged = std::mem::take(&mut self.staged);
        PENDING
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .extend(staged);
        Ok(())
    }
}

/// Staged files whose command finished, waiting for the run's outcome
/// (see the module docs).
static PENDING: Mutex<Vec<Staged>> = Mutex::new(Vec::new());

/// Renames every pending file over its target, in the order staged. On
/// failure the files not yet renamed are removed.
pub fn commit_pending() -> Result<(), CliError> {
    let mut live = STAGED.lock().unwrap_or_else(|p| p.into_inner());
    let staged = std::mem::take(&mut *PENDING.lock().unwrap_or_else(|p| p.into_inner()));
    let mut result = Ok(());
    for s in staged {
        let temp_path = s.temp.path().to_path_buf();
        live.retain(|p| p != &temp_path);
        if result.is_err() {
            // Dropping the temporary file removes it.
            continue;
        }
        if let Err(e) = s.temp.persist(&s.target) {
            // `e.file` is dropped here, which removes it.
            result = Err(CliError::Compute(format!(
                "cannot write `{}`: {}",
                s.target.display(),
                io_message(&e.error)
            )));
        }
    }
    if result.is_ok() {
        // The directory holds the outputs now: nothing to remove later.
        *CREATED_DIR.lock().unwrap_or_else(|p| p.into_inner()) = None;
    }
    result
}

/// Removes every pending temporary file (the run failed after its
/// command staged them), and an output directory this run created, if
/// it is empty now.
pub fn discard_pending() {
    let mut live = STAGED.lock().unwrap_or_else(|p| p.into_inner());
    let staged = std::mem::take(&mut *PENDING.lock().unwrap_or_else(|p| p.into_inner()));
    for s in staged {
        let p = s.temp.path();
        live.retain(|q| q != p);
        // `s.temp` is dropped here, which removes the file.
    }
    if let Some(dir) = CREATED_DIR.lock().unwrap_or_else(|p| p.into_inner()).take() {
        let _ = fs::remove_dir(dir);
    }
}

impl Drop for Outputs {
    fn drop(&mut self) {
        // NamedTempFile removes its file on drop; forget the paths too.
        if self.staged.is_empty() {
            return;
        }
        let mut live = STAGED.lock().unwrap_or_else(|p| p.into_inner());
        for s in &self.staged {
            let p = s.temp.path();
            live.retain(|q| q != p);
        }
    }
}

/// `PIPEDYN_TEST_COMMIT_DELAY_MS`: waits that long in [`Outputs::commit`],
/// with every file staged and none renamed (and nothing on stdout yet), so that tests can interrupt a run mid-write (the
/// hostile-environment tests do). Unset, as in normal use: no wait.
fn test_pause() {
    if let Some(ms) = std::env::var("PIPEDYN_TEST_COMMIT_DELAY_MS")
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
    {
        std::thread::sleep(Duration::from_millis(ms.min(60_000)));
    }
}

fn register(path: &Path) {
    STAGED
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .push(path.to_path_buf());
}

/// An output directory this run created (`reproduce --out`), removed again
/// if the run is interrupted before anything was renamed into it.
static CREATED_DIR: Mutex<Option<PathBuf>> = Mutex::new(None);

/// Records that this run created `dir` (see [`remove_all_staged`]).
pub fn created_dir(dir: Option<&Path>) {
    *CREATED_DIR.lock().unwrap_or_else(|p| p.into_inner()) = dir.map(Path::to_path_buf);
}

/// Removes every temporary file of this process (and an output directory
/// it created, if that is empty now) and keeps the registry
/// locked (the caller exits right after), so that no commit starts.
pub fn remove_all_staged() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    let mut live = STAGED.lock().unwrap_or_else(|p| p.into_inner());
    for p in live.drain(..) {
        let _ = fs::remove_file(p);
    }
    if let Some(dir) = CREATED_DIR.lock().unwrap_or_else(|p| p.into_inner()).take() {
        // Fails, as it should, if the directory is not empty.
        let _ = fs::remove_dir(dir);
    }
    live
}

/// [`remove_all_staged`] for the allocation-failure exit (`crate::alloc`):
/// without allocating and without waiting for a lock that the failing
/// thread may itself hold (then the files stay, for the next run's sweep
/// of stale temporary files).
pub fn remove_staged_on_alloc_failure() {
    if let Ok(mut live) = STAGED.try_lock() {
        for p in live.drain(..) {
            let _ = fs::remove_file(&p);
        }
    }
    if let Ok(mut dir) = CREATED_DIR.try_lock()
        && let Some(dir) = dir.take()
    {
        let _ = fs::remove_dir(dir);
    }
}

// ------------------------------------------------------ path checks

/// A validated output file path.
#[derive(Clone, Debug)]
pub struct OutFile(pub PathBuf);

impl OutFile {
    /// The path as JSON output reports it (`null` when the flag is absent).
    pub fn shown(file: &Option<OutFile>) -> Option<String> {
        file.as_ref().map(|f| f.0.display().to_string())
    }
}

/// Rejects two output flags naming the same file (the second write would
/// silently replace the first).
pub fn check_distinct_outputs(flags: &[(&str, &Option<PathBuf>)]) -> Result<(), CliError> {
    for (i, (fa, pa)) in flags.iter().enumerate() {
        for (fb, pb) in &flags[i + 1..] {
            if let (Some(a), Some(b)) = (pa, pb) {
                let same = a == b
                    || matches!((fs::canonicalize(parent_dir(a)), fs::canonicalize(parent_dir(b))),
                        (Ok(da), Ok(db)) if da == db && a.file_name() == b.file_name());
                if same {
                    return Err(CliError::Input(format!(
                        "{fa} and {fb} name the same file `{}`; give two different paths",
                        a.display()
                    )));
                }
            }
        }
    }
    Ok(())
}

/// Checks an output path before any work: its directory must exist and
/// accept a new file, it must not be a directory, and its name must fit the
/// 255-byte limit. `ext` requires an extension (e.g. `svg`).
pub fn check_out_file(
    flag: &str,
    path: &Option<PathBuf>,
    ext: Option<&str>,
) -> Result<Option<OutFile>, CliError> {
    let Some(path) = path else {
        return Ok(None);
    };
    let shown = path.display();
    if path.as_os_str().is_empty() || path.file_name().is_none() {
        return Err(CliError::Input(format!(
            "{flag} `{shown}` is not a file path"
        )));
    }
    // `Path` drops a trailing `/` or `/.` (`file_name` of `d/s.csv/` is
    // `s.csv`), but the system does not: writing there fails after the
    // work with ENOTDIR.
    let raw = path.as_os_str().as_encoded_bytes();
    if raw.ends_with(b"/") || raw.ends_with(b"/.") {
        return Err(CliError::Input(format!(
            "{flag} `{shown}` ends in `/`, which names a directory; give a file path"
        )));
    }
    if path.is_dir() {
        return Err(CliError::Input(format!(
            "{flag} `{shown}` is a directory; give a file path"
        )));
    }
    // Renaming over a device, pipe or socket would replace it (and root may).
    if let Ok(meta) = fs::metadata(path)
        && !meta.is_file()
    {
        return Err(CliError::Input(format!(
            "{flag} `{shown}` exists and is not a regular file; give a file path"
        )));
    }
    let dir = parent_dir(path);
    if !dir.is_dir() {
        return Err(CliError::Input(format!(
            "{flag} `{shown}`: directory `{}` does not exist",
            dir.display()
        )));
    }
    if let Some(ext) = ext {
        let ok = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case(ext));
        if !ok {
            return Err(CliError::Input(format!(
                "{flag} `{shown}` must end in .{ext} (figures are SVG; this build has no bitmap backend)"
            )));
        }
    }
    refuse_inputs(flag, path)?;
    probe_writable(flag, path)?;
    Ok(Some(OutFile(path.clone())))
}

/// The files this run reads (`--case`, `--w0`, `--v0`, `--samples`), by
/// flag, which no output may replace.
static INPUTS: Mutex<Vec<(String, PathBuf)>> = Mutex::new(Vec::new());

/// Records that this run reads `path` for `flag`, so that
/// [`check_out_file`] refuses an output naming the same file.
pub fn input_file(flag: &str, path: &Path) {
    INPUTS
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .push((flag.to_string(), path.to_path_buf()));
}

/// Refuses an output `path` that is one of the run's input files: the
/// same device and inode, so also through another spelling of the path,
/// a symbolic link or a hard link (issue 24 class 5).
fn refuse_inputs(flag: &str, path: &Path) -> Result<(), CliError> {
    if !path.exists() {
        // Nothing there yet: it is no input.
        return Ok(());
    }
    let inputs = INPUTS.lock().unwrap_or_else(|p| p.into_inner());
    for (input_flag, input) in inputs.iter() {
        if same_file(input, path) {
            return Err(CliError::Input(format!(
                "{flag} `{}` is the file {input_flag} `{}` reads; writing it would replace the \
                 input; give another path",
                path.display(),
                input.display()
            )));
        }
    }
    Ok(())
}

/// Whether `a` and `b` are one file (symbolic links followed).
#[cfg(unix)]
fn same_file(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt as _;
    match (fs::metadata(a), fs::metadata(b)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

/// Whether `a` and `b` are one file (their canonical paths agree).
#[cfg(not(unix))]
fn same_file(a: &Path, b: &Path) -> bool {
    matches!((fs::canonicalize(a), fs::canonicalize(b)), (Ok(a), Ok(b)) if a == b)
}

/// Checks an output directory before any work: it is a directory that
/// accepts new files, or it does not exist and its parent accepts new
/// directories.
pub fn check_out_dir(flag: &str, dir: &Path) -> Result<(), CliError> {
    if dir.exists() && !dir.is_dir() {
        return Err(CliError::Input(format!(
            "{flag} `{}` exists and is not a directory",
            dir.display()
        )));
    }
    if dir.is_dir() {
        return probe_writable(flag, &dir.join("probe"));
    }
    let parent = parent_dir(dir);
    if !parent.is_dir() {
        return Err(CliError::Input(format!(
            "{flag} `{}`: parent directory `{}` does not exist",
            dir.display(),
            parent.display()
        )));
    }
    probe_writable(flag, dir)
}

/// Creates the output directory if missing; returns whether it did (so
/// that a failed run can remove it again).
pub fn prepare_out_dir(flag: &str, dir: &Path) -> Result<bool, CliError> {
    check_out_dir(flag, dir)?;
    if dir.is_dir() {
        return Ok(false);
    }
    fs::create_dir_all(dir).map_err(|e| {
        CliError::Input(format!(
            "{flag} `{}`: cannot create the directory: {}",
            dir.display(),
            join_lines(&e.to_string())
        ))
    })?;
    Ok(true)
}
