//! Reading an input file's text with the same guards for every kind of
//! input (case files, initial-condition CSV files, sample files): a regular
//! file only, never a directory, device, FIFO or socket (which could block
//! or never end: `--w0 /dev/zero`, a FIFO with no writer, issue 24 classes
//! 3 and 4), of at most [`MAX_INPUT_FILE_BYTES`], read with that cap even
//! if the file grows meanwhile.
//!
//! The kind is checked on the path's metadata before the file is opened,
//! and the file is opened non-blocking (a FIFO swapped in between the two
//! steps cannot block the open) and checked again on the open descriptor.

use std::io::Read as _;
use std::path::Path;

/// Largest input file read, in bytes (16 MiB; the paper's case is 1 KiB,
/// a 16 MiB initial-condition CSV about 500,000 rows).
pub const MAX_INPUT_FILE_BYTES: u64 = 16 << 20;

/// The limit as messages state it.
pub const MAX_INPUT_FILE_TEXT: &str = "16 MiB";

/// Why an input file was not read: a one-line reason without the path
/// (the caller names the path and the option).
pub fn read_text(path: &Path, kind: &str) -> Result<String, String> {
    let not_regular =
        || format!("not a regular file (a directory, device or pipe cannot be {kind})");
    let too_big =
        || format!("larger than the limit of {MAX_INPUT_FILE_BYTES} bytes ({MAX_INPUT_FILE_TEXT})");
    let meta = std::fs::metadata(path).map_err(|e| e.to_string())?;
    if !meta.is_file() {
        return Err(not_regular());
    }
    if meta.len() > MAX_INPUT_FILE_BYTES {
        return Err(too_big());
    }
    let mut open = std::fs::OpenOptions::new();
    open.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt as _;
        open.custom_flags(libc::O_NONBLOCK);
    }
    let file = open.open(path).map_err(|e| e.to_string())?;
    if !file.metadata().map_err(|e| e.to_string())?.is_file() {
        return Err(not_regular());
    }
    let mut bytes = Vec::new();
    file.take(MAX_INPUT_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > MAX_INPUT_FILE_BYTES {
        return Err(too_big());
    }
    String::from_utf8(bytes).map_err(|_| "not UTF-8 text".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn irregular_and_oversized_files_are_refused_without_blocking() {
        // Issue 24, classes 3 and 4: a device that never ends, a
        // directory, a FIFO with no writer (opening it for reading would
        // block forever), a sparse file past the cap.
        let dir = tempfile_dir();
        let fifo = dir.join("fifo.csv");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        let big = dir.join("big.csv");
        std::fs::File::create(&big)
            .unwrap()
            .set_len(MAX_INPUT_FILE_BYTES + 1)
            .unwrap();
        for p in [Path::new("/dev/zero"), dir.as_path()] {
            let e = read_text(p, "a test file").unwrap_err();
            assert!(e.starts_with("not a regular file"), "{e}");
        }
        if made.is_ok_and(|s| s.success()) {
            let e = read_text(&fifo, "a test file").unwrap_err();
            assert!(e.starts_with("not a regular file"), "{e}");
        }
        let e = read_text(&big, "a test file").unwrap_err();
        assert!(e.contains("16 MiB"), "{e}");
        let ok = dir.join("ok.csv");
        std::fs::write(&ok, "0,0\n1,0\n").unwrap();
        assert_eq!(read_text(&ok, "x").unwrap(), "0,0\n1,0\n");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A fresh directory under the system's temporary directory.
    fn tempfile_dir() -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!(
            "pipedyn-input-file-test-{}-{:?}",
            std::process::id(),
            std::thread::current().id()
        ));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }
}
