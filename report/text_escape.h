#pragma once
// Escaping for the three text sinks the report writes into: HTML, Markdown tables and PLplot
// strings (where '#' starts an escape sequence). Names of runs, folders and metrics come from
// user-chosen paths and scenario files, so none of them is trusted to be plain.
#include <filesystem>
#include <string>

namespace testbed::report {

// &, <, >, " and ' as entities: safe both in element text and in quoted attributes.
std::string html_escape(const std::string& text);

// A relative path as a URL for href/src: '/'-separated, each segment percent-encoded so
// spaces, '#' and '?' in folder names do not break the link.
std::string url_path(const std::filesystem::path& relative);

// Markdown table cell text: backslash-escapes the characters that would end the cell (|) or
// start emphasis, code or links; newlines become spaces.
std::string markdown_escape(const std::string& text);

// PLplot text: '#' doubled so it is drawn rather than read as an escape.
std::string plplot_escape(const std::string& text);

}  // namespace testbed::report
