#pragma once
// OUTDIR of a run (docs/file-format.md, "The output folder"): a run never
// destroys another run's results unless told to. Opening one takes an
// exclusive lock (OUTDIR/capsim.lock, flock) before any file is touched, so a
// second process refuses without harming the first; the lock goes with the
// process, kill -9 included.
#include <filesystem>
#include <string>

namespace capsim {

enum class FolderUse {
  kNewRun,     // refuse a folder that holds a run, finished or not
  kOverwrite,  // --overwrite: remove the previous run's files first
  kRestart,    // --restart: continue the run the folder holds
};

class OutputFolder {
 public:
  OutputFolder(const std::filesystem::path& dir, FolderUse use);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int lock_fd_ = -1;
};

// The files a run writes into OUTDIR (their temporaries included).
bool holds_run_files(const std::filesystem::path& dir);

// How the run in dir ended, as its run.h5 (or summary.json) says; "" if neither says.
std::string stored_run_status(const std::filesystem::path& dir);

}  // namespace capsim
