// Runs an executable as a user would (through the shell, arguments quoted),
// for tests of the tools' command lines.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>
#include <vector>

namespace lucid::test {

struct ProcessResult {
    int exit_code;       // -1 when it did not exit normally
    std::string output;  // stdout and stderr together
};

inline std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// `working_dir`, when given, is where it runs (relative paths in `args` resolve there).
inline ProcessResult run_process(const std::string& executable, const std::vector<std::string>& args,
                                 const std::string& working_dir = {}) {
    std::string cmd = (working_dir.empty() ? "" : "cd " + shell_quote(working_dir) + " && ") + shell_quote(executable);
    for (const auto& a : args) cmd += " " + shell_quote(a);
    cmd += " 2>&1";
    ProcessResult r{-1, {}};
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) r.output += buf;
    const int status = pclose(p);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace lucid::test
