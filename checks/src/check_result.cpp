#include "ocpaudit/checks/check_result.hpp"

namespace ocpaudit {

const char* to_string(check_status status)
{
    switch (status) {
    case check_status::pass: return "pass";
    case check_status::fail: return "fail";
    case check_status::inconclusive: return "inconclusive";
    case check_status::skipped: return "skipped";
    }
    return "?";
}

int severity(check_status status)
{
    switch (status) {
    case check_status::skipped: return 0;
    case check_status::pass: return 1;
    case check_status::inconclusive: return 2;
    case check_status::fail: return 3;
    }
    return 3;
}

check_status overall_verdict(const std::vector<check_result>& checks)
{
    bool inconclusive = false;
    for (const auto& c : checks) {
        if (c.status == check_status::fail) return check_status::fail;
        if (c.status == check_status::inconclusive) inconclusive = true;
    }
    return inconclusive ? check_status::inconclusive : check_status::pass;
}

} // namespace ocpaudit
