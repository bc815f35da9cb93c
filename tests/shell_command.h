#pragma once
// A shell command's output (stdout and stderr together) and exit status, for
// the tests that ask xmllint.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace catapult::test_files {

struct Command {
    std::string output;
    int status = -1;
};

inline Command shell(const std::string& cmd) {
    Command c;
    FILE* p = popen((cmd + " 2>&1").c_str(), "r");
    if (!p) return c;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, p)) c.output += buf;
    const int raw = pclose(p);
    c.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return c;
}

inline bool haveXmllint() { return shell("command -v xmllint").status == 0; }

}  // namespace catapult::test_files
