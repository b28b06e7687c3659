// output_files.h: the last stage. The files of a run replace their targets as
// one set, or not at all, even if the process is killed part-way:
//  - a lock on the folder serializes runs into it (a second one waits);
//  - every file is written and synced in a staging folder inside it;
//  - a journal naming the set is synced: from then on the set is committed;
//  - the staged files are renamed over their targets, and the journal goes.
// A run that finds a journal first completes the set it names (roll forward);
// one that finds a staging folder without a journal removes it (roll back).
// Catchable termination signals wait until the set is in place.
#ifndef GEN_OUTPUT_FILES_H
#define GEN_OUTPUT_FILES_H

#include <string>
#include <vector>

struct OutputFile {
    std::string path, content;
};

// The names, inside the output folder, of the staging folder and the journal.
extern const char *const staging_name;
extern const char *const journal_name;

// Every file must be in one folder. A target that exists and is not a
// regular file or a symbolic link is refused; an existing file's mode is
// kept. Throws gen_error naming the file that could not be written, with
// the targets as they were. fail_after >= 0 is a test hook: fail as if the
// write of file number fail_after failed.
void write_all(const std::vector<OutputFile> &files, long fail_after = -1);

#endif
