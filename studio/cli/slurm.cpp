#include "slurm.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <sstream>

#include "tfs/core/error.h"

extern char** environ;

namespace tfs::cli::slurm {
namespace {

std::string joined(const std::vector<std::string>& parts, char sep) {
    std::string s;
    for (const std::string& p : parts) {
        if (!s.empty()) s += sep;
        s += p;
    }
    return s;
}

std::string firstLine(const std::string& text) {
    const std::string line = text.substr(0, text.find('\n'));
    return line.empty() ? std::string("no message") : line;
}

/// Lines "ID|STATE|REASON" into a map (sacct's states may carry " by UID": cut there).
std::map<std::string, TaskState> parseStates(const std::string& text) {
    std::map<std::string, TaskState> states;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::istringstream fields(line);
        std::string id, state, reason;
        std::getline(fields, id, '|');
        std::getline(fields, state, '|');
        std::getline(fields, reason, '|');
        if (id.empty()) continue;
        state = state.substr(0, state.find(' '));
        states[id] = {state, reason};
    }
    return states;
}

}  // namespace

ToolResult runTool(const std::vector<std::string>& argv) {
    ToolResult r;
    std::array<int, 2> out{-1, -1}, err{-1, -1};
    if (pipe2(out.data(), O_CLOEXEC) != 0) return r;
    if (pipe2(err.data(), O_CLOEXEC) != 0) {
        close(out[0]);
        close(out[1]);
        return r;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_adddup2(&actions, err[1], 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = -1;
    const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    close(err[1]);
    // Both pipes read together: a tool that fills one while we wait on the other never stalls.
    std::array<pollfd, 2> fds{{{out[0], POLLIN, 0}, {err[0], POLLIN, 0}}};
    std::array<std::string*, 2> sinks{&r.out, &r.err};
    int open = 2;
    while (spawned == 0 && open > 0 && poll(fds.data(), fds.size(), -1) > 0) {
        for (std::size_t i = 0; i < fds.size(); ++i) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP))) continue;
            char buffer[4096];
            const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
            if (n > 0) {
                sinks[i]->append(buffer, static_cast<std::size_t>(n));
            } else {
                fds[i].fd = -1;
                --open;
            }
        }
    }
    close(out[0]);
    close(err[0]);
    if (spawned != 0) {
        r.err = argv[0] + ": cannot run it";
        return r;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

bool available(const std::string& tool) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty() && access((dir + "/" + tool).c_str(), X_OK) == 0) return true;
    return false;
}

std::string submit(const std::vector<std::string>& args, const std::string& script) {
    std::vector<std::string> argv{"sbatch", "--parsable"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.push_back(script);
    const ToolResult r = runTool(argv);
    // --parsable prints "ID" or "ID;CLUSTER".
    const std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
    if (r.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
        throw Error("sbatch " + script + " failed: " + firstLine(r.err + r.out));
    return id;
}

std::map<std::string, TaskState> queued(const std::vector<std::string>& jobs) {
    if (jobs.empty()) return {};
    const ToolResult r = runTool({"squeue", "-h", "-r", "-j", joined(jobs, ','), "-o", "%i|%T|%r"});
    // squeue fails on a list of only finished jobs ("Invalid job id specified"): none is queued.
    if (r.status != 0 && r.err.find("Invalid job id") != std::string::npos) return {};
    if (r.status != 0) throw Error("squeue failed: " + firstLine(r.err + r.out));
    return parseStates(r.out);
}

std::optional<std::map<std::string, TaskState>> accounted(const std::vector<std::string>& jobs) {
    if (jobs.empty() || !available("sacct")) return std::nullopt;
    const ToolResult r =
        runTool({"sacct", "-n", "-P", "-X", "-j", joined(jobs, ','), "-o", "JobID,State,Reason"});
    if (r.status != 0) return std::nullopt;  // e.g. "Slurm accounting storage is disabled"
    return parseStates(r.out);
}

void cancel(const std::vector<std::string>& ids) {
    if (ids.empty()) return;
    std::vector<std::string> argv{"scancel"};
    argv.insert(argv.end(), ids.begin(), ids.end());
    const ToolResult r = runTool(argv);
    if (r.status != 0) throw Error("scancel failed: " + firstLine(r.err + r.out));
}

}  // namespace tfs::cli::slurm
