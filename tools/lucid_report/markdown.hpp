// The two documents as Markdown: how they were made, the machine, then
// each section's prose, tables, charts (images/<file>) and conclusion.
#pragma once

#include <string>
#include <vector>

#include "tools/lucid_report/report.hpp"

namespace lucid::report {

// Where and how the figures were measured, stated at the top of both documents.
struct RunInfo {
    std::string command;                 // the one command that regenerates the documents
    std::string report_command;          // the lucid-report invocation of this run
    std::string cpu, memory;             // "Intel Xeon ... x 2", "24.0 GiB"
    std::string gl_renderer, gl_version;
    std::string build_type, date;
    std::string load_start, load_end;    // /proc/loadavg's three averages
    int repetitions = 0;
    bool quick = false;
};

// A GitHub table; the caption, when there is one, comes first. Columns whose
// every cell starts like a number are right-aligned.
std::string markdown_table(const Table& table);

std::string markdown_document(Document document, const RunInfo& run, const std::vector<Section>& sections);

}  // namespace lucid::report
