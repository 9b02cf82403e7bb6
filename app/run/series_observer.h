// series.csv: one row per sample. The rows follow the run's samples (RunView::series), so a resumed
// run rewrites the file from the samples its checkpoint holds and the bytes equal an uninterrupted
// run's.
#pragma once

#include <memory>
#include <string>

#include "app/run/output_files.h"
#include "app/run/run_observer.h"

namespace saw {

class SeriesObserver : public RunObserver {
 public:
  explicit SeriesObserver(const std::string& outDir);
  std::string_view name() const override { return "series"; }
  Real nextDueTime() const override { return kNeverDue; }  // rows come with the samples
  void onTime(const RunView& view) override;
  void finish(const RunView& view) override;

 private:
  SeriesWriter writer_;
  std::size_t written_ = 0;
};

}  // namespace saw
