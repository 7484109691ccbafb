#pragma once

#include "core/base/error.h"

#include <QString>

namespace swarmtrack {

// The user's view of what core reports: errors and progress stages. Core messages stay English (the
// command line and logs show them); the GUI shows a translated sentence for the error's category,
// where it happened, and the core message as the detail.

// What went wrong, e.g. "The file is not in the expected format."
QString ErrorSummary(ErrorCode code);

// "rig.yml, line 12, field “K”"; empty when the location is empty.
// `fallback_file` names the file when the location does not.
QString ErrorLocationText(const ErrorLocation& location, const QString& fallback_file = {});

// The summary, the location on its own line ("Location: ...") and the core
// message ("Details: ..."), for error dialogs.
QString ErrorText(const Error& error, const QString& fallback_file = {});
// The same for any exception: a swarmtrack::Error as above, anything else
// (std::bad_alloc, cv::Exception) as its what().
QString ErrorText(const std::exception& error, const QString& fallback_file = {});

// A progress stage of core (Progress::stage: "background", "detect",
// "reconstruct", "render", "write") as a translated noun; unknown stages are
// returned as they are.
QString StageText(const QString& stage);

}  // namespace swarmtrack
