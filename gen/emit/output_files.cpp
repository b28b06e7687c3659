// output_files.cpp: a set of files replaced at once, through a staging
// folder and a journal (see output_files.h).
#include "output_files.h"
#include "error.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

const char *const staging_name = ".wheelgen-staging";
const char *const journal_name = ".wheelgen-journal";

namespace {

// The journal's last line: a journal without it was cut short, and its set
// was never committed.
const std::string journal_end = "end of set\n";

std::string errno_text(const char *what) { return std::string(what) + ": " + std::strerror(errno); }

// The folder of path ("." for a bare name) and the name inside it.
std::string folder_of(const std::string &path)
{
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_of(const std::string &path) { return path.substr(path.rfind('/') + 1); }

void sync_folder(const std::string &dir)
{
    int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd < 0 || fsync(fd) != 0) {
        std::string why = errno_text("cannot sync the folder");
        if (fd >= 0) close(fd);
        throw gen_error(dir, why);
    }
    close(fd);
}

void write_file(const std::string &path, const std::string &content, mode_t mode)
{
    int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_EXCL, 0644);
    if (fd < 0) throw gen_error(path, errno_text("cannot create"));
    const char *p = content.data();
    size_t left = content.size();
    bool ok = mode == 0 || fchmod(fd, mode) == 0;
    while (ok && left > 0) {
        ssize_t n = write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        ok = n >= 0;
        if (ok) p += n, left -= static_cast<size_t>(n);
    }
    ok = ok && fsync(fd) == 0;
    std::string why = errno_text("cannot write");
    if (close(fd) != 0 && ok) ok = false, why = errno_text("cannot write");
    if (!ok) throw gen_error(path, why);
}

// Every entry of the staging folder, then the folder itself.
void remove_staging(const std::string &staging)
{
    if (DIR *d = opendir(staging.c_str())) {
        while (dirent *e = readdir(d))
            if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, ".."))
                unlink((staging + "/" + e->d_name).c_str());
        closedir(d);
    }
    rmdir(staging.c_str());
}

// The names a complete journal lists, or none for a missing or cut one.
std::vector<std::string> journal_names(const std::string &journal)
{
    std::string text;
    int fd = open(journal.c_str(), O_RDONLY);
    if (fd < 0) return {};
    char buf[4096];
    for (ssize_t n; (n = read(fd, buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(n));
    close(fd);
    if (text.size() < journal_end.size() || text.compare(text.size() - journal_end.size(), journal_end.size(), journal_end))
        return {};
    text.resize(text.size() - journal_end.size());
    std::vector<std::string> names;
    for (size_t start = 0, nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
        names.push_back(text.substr(start, nl - start));
    return names;
}

// Renames every staged file of the set over its target. A name already
// moved is skipped, so an interrupted roll forward can run again.
void apply(const std::string &dir, const std::vector<std::string> &names)
{
    const std::string staging = dir + "/" + staging_name;
    for (auto &n : names) {
        std::string from = staging + "/" + n, to = dir + "/" + n;
        if (rename(from.c_str(), to.c_str()) != 0 && errno != ENOENT)
            throw gen_error(to, errno_text("cannot replace (the next run into this folder completes the set)"));
    }
    sync_folder(dir);
    unlink((dir + "/" + journal_name).c_str());
    remove_staging(staging);
}

// What an earlier run left: a committed set is completed, anything else
// staged is removed.
void recover(const std::string &dir)
{
    const std::string journal = dir + "/" + journal_name;
    std::vector<std::string> names = journal_names(journal);
    if (!names.empty()) {
        apply(dir, names);
        return;
    }
    unlink(journal.c_str());
    remove_staging(dir + "/" + staging_name);
}

// The mode a new file keeps: an existing target's, or 0 for the default.
mode_t target_mode(const std::string &path)
{
    struct stat st;
    if (lstat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return 0;
        throw gen_error(path, errno_text("cannot read"));
    }
    if (S_ISLNK(st.st_mode)) return 0;
    if (!S_ISREG(st.st_mode)) throw gen_error(path, "exists and is not a regular file: remove it first");
    return st.st_mode & 07777;
}

// Holds an exclusive lock on the folder, and defers the catchable
// termination signals, for its lifetime.
class SetGuard {
public:
    explicit SetGuard(const std::string &dir)
    {
        sigset_t block;
        sigemptyset(&block);
        for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&block, s);
        sigprocmask(SIG_BLOCK, &block, &saved_);
        fd_ = open(dir.c_str(), O_RDONLY | O_DIRECTORY);
        if (fd_ < 0) {
            std::string why = errno_text("cannot open the output folder");
            sigprocmask(SIG_SETMASK, &saved_, nullptr);
            throw gen_error(dir, why);
        }
        while (flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
        }
    }
    ~SetGuard()
    {
        close(fd_);
        sigprocmask(SIG_SETMASK, &saved_, nullptr);
    }
    SetGuard(const SetGuard &) = delete;
    SetGuard &operator=(const SetGuard &) = delete;

private:
    int fd_;
    sigset_t saved_;
};

}  // namespace

void write_all(const std::vector<OutputFile> &files, long fail_after)
{
    if (files.empty()) return;
    const std::string dir = folder_of(files[0].path);
    for (auto &f : files)
        if (folder_of(f.path) != dir) throw gen_error(f.path, "not in the output folder " + dir);
    SetGuard guard(dir);
    recover(dir);

    const std::string staging = dir + "/" + staging_name;
    std::string journal_text;
    try {
        std::vector<mode_t> modes;
        for (auto &f : files) modes.push_back(target_mode(f.path));
        if (mkdir(staging.c_str(), 0700) != 0) throw gen_error(staging, errno_text("cannot create"));
        for (size_t i = 0; i < files.size(); ++i) {
            if (fail_after >= 0 && static_cast<long>(i) == fail_after)
                throw gen_error(files[i].path, "cannot write: failure injected by --fail-after");
            write_file(staging + "/" + base_of(files[i].path), files[i].content, modes[i]);
            journal_text += base_of(files[i].path) + "\n";
        }
        sync_folder(staging);
        write_file(dir + "/" + journal_name, journal_text + journal_end, 0);
        sync_folder(dir);
    } catch (...) {
        unlink((dir + "/" + journal_name).c_str());
        remove_staging(staging);
        throw;
    }
    // Committed: from here an error leaves the journal for the next run.
    std::vector<std::string> names;
    for (auto &f : files) names.push_back(base_of(f.path));
    apply(dir, names);
}
