// output_files.cpp: write-to-temporary, then rename with rollback.
#include "output_files.h"
#include "error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <set>
#include <unistd.h>

namespace {

std::string temp_name(const std::string &path, const char *what)
{
    return path + "." + what + "." + std::to_string(static_cast<long>(getpid()));
}

void write_file(const std::string &path, const std::string &content)
{
    int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_EXCL, 0644);
    if (fd < 0) throw gen_error(path, std::string("cannot create: ") + std::strerror(errno));
    const char *p = content.data();
    size_t left = content.size();
    while (left > 0) {
        ssize_t n = write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            int err = errno;
            close(fd);
            unlink(path.c_str());
            throw gen_error(path, std::string("cannot write: ") + std::strerror(err));
        }
        p += n;
        left -= static_cast<size_t>(n);
    }
    if (fsync(fd) != 0 || close(fd) != 0) {
        int err = errno;
        unlink(path.c_str());
        throw gen_error(path, std::string("cannot write: ") + std::strerror(err));
    }
}

// The folder of path ("." for a bare name).
std::string folder_of(const std::string &path)
{
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

// A rename is durable once its folder is synced: each folder once, after
// all the renames into it.
void sync_folders(const std::vector<OutputFile> &files)
{
    std::set<std::string> folders;
    for (auto &f : files) folders.insert(folder_of(f.path));
    for (auto &d : folders) {
        int fd = open(d.c_str(), O_RDONLY | O_DIRECTORY);
        if (fd < 0 || fsync(fd) != 0) {
            int err = errno;
            if (fd >= 0) close(fd);
            throw gen_error(d, std::string("the files are in place, but syncing the folder failed: ") +
                                   std::strerror(err));
        }
        close(fd);
    }
}

}  // namespace

void write_all(const std::vector<OutputFile> &files, long fail_after)
{
    std::vector<std::string> temps;
    auto discard = [&]() {
        for (auto &t : temps) unlink(t.c_str());
    };
    try {
        for (size_t i = 0; i < files.size(); ++i) {
            if (fail_after >= 0 && static_cast<long>(i) == fail_after)
                throw gen_error(files[i].path, "cannot write: failure injected by --fail-after");
            std::string t = temp_name(files[i].path, "new");
            write_file(t, files[i].content);
            temps.push_back(t);
        }
    } catch (...) {
        discard();
        throw;
    }

    // Move each old file aside, then the new one in; undo all on any failure.
    std::vector<std::string> backups(files.size());
    std::vector<bool> had_old(files.size(), false);
    size_t done = 0;
    for (; done < files.size(); ++done) {
        const std::string &target = files[done].path;
        std::string backup = temp_name(target, "old");
        bool ok = true;
        if (access(target.c_str(), F_OK) == 0) {
            ok = rename(target.c_str(), backup.c_str()) == 0;
            had_old[done] = ok;
            backups[done] = backup;
        }
        if (ok) ok = rename(temps[done].c_str(), target.c_str()) == 0;
        if (!ok) {
            int err = errno;
            if (had_old[done]) rename(backups[done].c_str(), target.c_str());
            for (size_t i = 0; i < done; ++i) {
                if (had_old[i])
                    rename(backups[i].c_str(), files[i].path.c_str());
                else
                    unlink(files[i].path.c_str());
            }
            for (size_t i = done; i < temps.size(); ++i) unlink(temps[i].c_str());
            throw gen_error(target, std::string("cannot replace: ") + std::strerror(err));
        }
    }
    for (size_t i = 0; i < files.size(); ++i)
        if (had_old[i]) unlink(backups[i].c_str());
    sync_folders(files);
}
