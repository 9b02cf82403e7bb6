#include "app/run/series_observer.h"

namespace saw {

SeriesObserver::SeriesObserver(const std::string& outDir) : writer_(outDir + "/series.csv") {}

void SeriesObserver::onTime(const RunView& view) {
  for (; written_ < view.series.size(); ++written_) writer_.write(view.series[written_]);
}

void SeriesObserver::finish(const RunView& view) {
  onTime(view);
  writer_.finish();
}

}  // namespace saw
