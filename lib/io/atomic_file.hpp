#pragma once
// Output is written to a temporary file beside the target, NAME.tmp.PID, flushed to the disk (fsync),
// renamed over the target, and the directory flushed: a crash, an interrupt or a power cut never
// leaves a half-written file under the target's name.
#include <string>

namespace hardpack {

// When the write fails (the directory was removed during the run, the disk is full), the contents are
// not discarded: they go to $TMPDIR (else /tmp), else the current directory, as
// hardpack-kept-PID-NAME, and the std::runtime_error names the target, the system's reason and the
// file that holds the contents.
void write_file_atomically(const std::string& path, const std::string& contents);

// Removes what killed processes left beside `path`: files NAME.tmp.PID or NAME.tmp.PID.EXT, where
// NAME is the target's name or starts with it and a dot (OUT.json.checkpoint.json for OUT.json), and
// no process PID is running.
void remove_stale_temporaries(const std::string& path);

}  // namespace hardpack
