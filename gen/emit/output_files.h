// output_files.h: the last stage. All files of a run are written, or none:
// each goes to a temporary beside its target, then all are renamed into place;
// a failure part-way restores every target that was already replaced. Each
// file is synced before its rename, and each folder after them, so a run
// that returns has its files on disk.
#ifndef GEN_OUTPUT_FILES_H
#define GEN_OUTPUT_FILES_H

#include <string>
#include <vector>

struct OutputFile {
    std::string path, content;
};

// Throws gen_error naming the file that could not be written. fail_after >= 0
// is a test hook: fail as if the write of file number fail_after failed.
void write_all(const std::vector<OutputFile> &files, long fail_after = -1);

#endif
