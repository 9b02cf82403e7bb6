#include "render/movie_concat.h"
#include "render/av_error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <algorithm>
#include <cstring>
#include <deque>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>

#include "render/io_error.h"
#include "render/write_faults.h"

namespace saw {

namespace {

// One MP4 opened for reading, with its video stream.
struct Input {
  std::string path;
  AVFormatContext* format = nullptr;
  AVStream* stream = nullptr;

  explicit Input(const std::string& p) : path(p) {
    av_log_set_level(AV_LOG_ERROR);
    int rc = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
    if (rc < 0) throw std::runtime_error("movie " + path + ": cannot open: " + avError(rc));
    // The MP4 sample entry of MPEG-4 part 2 carries no frame size; the stream info reads it.
    rc = avformat_find_stream_info(format, nullptr);
    if (rc < 0) {
      avformat_close_input(&format);
      throw std::runtime_error("movie " + path + ": cannot read the stream parameters: " + avError(rc));
    }
    const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index < 0) {
      avformat_close_input(&format);
      throw std::runtime_error("movie " + path + ": no video stream");
    }
    stream = format->streams[index];
  }
  ~Input() { avformat_close_input(&format); }
  Input(const Input&) = delete;
  Input& operator=(const Input&) = delete;

  // The next packet of the video stream into pkt; false at the end of the file.
  bool next(AVPacket* pkt) {
    for (;;) {
      const int rc = av_read_frame(format, pkt);
      if (rc == AVERROR_EOF) return false;
      if (rc < 0) throw std::runtime_error("movie " + path + ": cannot read: " + avError(rc));
      if (pkt->stream_index == stream->index) return true;
      av_packet_unref(pkt);
    }
  }
};

struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
using PacketPtr = std::unique_ptr<AVPacket, PacketDeleter>;

PacketPtr newPacket() {
  PacketPtr p(av_packet_alloc());
  if (!p) throw std::runtime_error("movie: out of memory");
  return p;
}

// Same codec, size and codec headers (SPS/PPS for H.264): then the packets of both files decode
// with one set of headers, which is what a single MP4 track carries.
void requireSameStream(const AVCodecParameters* a, const std::string& firstPath, const Input& other) {
  const AVCodecParameters* b = other.stream->codecpar;
  std::string what;
  if (a->codec_id != b->codec_id)
    what = std::string("codec ") + avcodec_get_name(b->codec_id) + ", expected " + avcodec_get_name(a->codec_id);
  else if (a->width != b->width || a->height != b->height)
    what = "frame size " + std::to_string(b->width) + "x" + std::to_string(b->height) + ", expected " +
           std::to_string(a->width) + "x" + std::to_string(a->height);
  else if (a->extradata_size != b->extradata_size ||
           (a->extradata_size > 0 && std::memcmp(a->extradata, b->extradata, a->extradata_size) != 0))
    what = "codec headers differ (different encoder settings)";
  if (!what.empty())
    throw std::runtime_error("movie " + other.path + ": cannot join to " + firstPath + ": " + what);
}

// The output MP4 and the packets not yet handed to the muxer.
//
// Decode timestamps: pts are copied (absolute frame indices). With B-frames a packet's dts lies before
// its pts by the encoder's reordering delay, and each segment's encoder starts its dts from its own
// first frames, so at a joint a segment's first dts can fall at or before the previous segment's
// last one (it does when the new segment's first frames are spaced wider than the previous segment's
// last ones). The MP4 track needs strictly increasing dts with dts <= pts, and any such dts sequence
// decodes the same packets in the same order. So the last packets are held in a short queue and, at
// such a joint, the held packets' dts are lowered just enough (lowering keeps dts <= pts); the
// packets' order, pts, and hence every frame's time and picture are unchanged. Without B-frames
// (MPEG-4 fallback) dts = pts and nothing is moved. Turning B-frames off instead would change the
// bitstream of every movie, also of runs that are never checkpointed.
class Output {
 public:
  Output(const std::string& tmpPath, const Input& first) : path_(tmpPath) {
    int rc = avformat_alloc_output_context2(&format_, nullptr, "mp4", path_.c_str());
    if (rc < 0 || !format_) fail("cannot create the MP4 muxer", rc);
    stream_ = avformat_new_stream(format_, nullptr);
    if (!stream_) fail("out of memory", 0);
    rc = avcodec_parameters_copy(stream_->codecpar, first.stream->codecpar);
    if (rc < 0) fail("cannot copy the stream parameters", rc);
    stream_->codecpar->codec_tag = 0;
    stream_->time_base = first.stream->time_base;
    stream_->avg_frame_rate = first.stream->avg_frame_rate;
    rc = avio_open(&format_->pb, path_.c_str(), AVIO_FLAG_WRITE);
    if (rc < 0) failWrite("cannot open for writing", rc);
    AVDictionary* options = nullptr;
    av_dict_set(&options, "movflags", "+faststart", 0);
    rc = avformat_write_header(format_, &options);
    av_dict_free(&options);
    if (rc < 0) failWrite("cannot write the MP4 header", rc);
  }
  ~Output() { close(); }
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;

  AVRational timeBase() const { return stream_->time_base; }

  // Queue pkt (timestamps in timeBase()); writes the oldest packets once the queue is long enough.
  void add(PacketPtr pkt) {
    pkt->stream_index = stream_->index;
    pkt->pos = -1;
    if (!pending_.empty() && pkt->dts <= pending_.back()->dts) {
      std::int64_t below = pkt->dts;
      for (auto it = pending_.rbegin(); it != pending_.rend() && (*it)->dts >= below; ++it) {
        (*it)->dts = below - 1;
        below = (*it)->dts;
      }
      if (pending_.front()->dts <= writtenDts_) fail("decode timestamps cannot be made increasing", 0);
    } else if (pending_.empty() && pkt->dts <= writtenDts_) {
      fail("decode timestamps cannot be made increasing", 0);
    }
    pending_.push_back(std::move(pkt));
    if (pending_.size() > kHeld) writeOldest();
  }

  // Write the held packets and the index.
  void finish() {
    while (!pending_.empty()) writeOldest();
    int rc = av_write_trailer(format_);
    if (rc >= 0 && format_->pb) rc = format_->pb->error;
    if (rc >= 0 && writeFailureInjected(path_)) rc = AVERROR(ENOSPC);
    if (rc < 0) failWrite("cannot write the MP4 index", rc);
    close();
  }

 private:
  // More than the deepest reordering of any encoder setting used (x264 b-pyramid reorders <= 4).
  static constexpr std::size_t kHeld = 32;

  [[noreturn]] void fail(const std::string& what, int code) {
    close();
    throw std::runtime_error("movie " + path_ + ": " + what + (code ? ": " + avError(code) : std::string()));
  }
  [[noreturn]] void failWrite(const std::string& what, int code) {
    close();
    // Named as published: path_ is the temporary PATH.tmp.
    const std::string published = path_.size() > 4 ? path_.substr(0, path_.size() - 4) : path_;
    throw IoError("cannot write movie " + published + ": " + what + (code ? ": " + avError(code) : std::string()));
  }
  void writeOldest() {
    PacketPtr p = std::move(pending_.front());
    pending_.pop_front();
    writtenDts_ = p->dts;
    const int rc = av_interleaved_write_frame(format_, p.get());
    if (rc < 0) failWrite("cannot write a packet", rc);
  }
  void close() {
    pending_.clear();
    if (format_ && format_->pb) avio_closep(&format_->pb);
    avformat_free_context(format_);
    format_ = nullptr;
  }

  std::string path_;
  AVFormatContext* format_ = nullptr;
  AVStream* stream_ = nullptr;
  std::deque<PacketPtr> pending_;
  std::int64_t writtenDts_ = std::numeric_limits<std::int64_t>::min();
};

void copyAll(const std::vector<std::string>& parts, const std::string& tmp) {
  std::unique_ptr<Input> first = std::make_unique<Input>(parts.front());
  Output out(tmp, *first);
  struct ParamsDeleter {
    void operator()(AVCodecParameters* p) const { avcodec_parameters_free(&p); }
  };
  std::unique_ptr<AVCodecParameters, ParamsDeleter> firstParams(avcodec_parameters_alloc());
  if (!firstParams || avcodec_parameters_copy(firstParams.get(), first->stream->codecpar) < 0)
    throw std::runtime_error("movie: out of memory");
  const AVRational tb = out.timeBase();
  // The latest pts of the segments copied so far: the next segment must start after it.
  std::int64_t maxPts = std::numeric_limits<std::int64_t>::min();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    std::unique_ptr<Input> in = i == 0 ? std::move(first) : std::make_unique<Input>(parts[i]);
    if (i > 0) requireSameStream(firstParams.get(), parts.front(), *in);
    const std::int64_t before = maxPts;
    for (PacketPtr pkt = newPacket(); in->next(pkt.get()); pkt = newPacket()) {
      if (pkt->pts == AV_NOPTS_VALUE || pkt->dts == AV_NOPTS_VALUE)
        throw std::runtime_error("movie " + in->path + ": a packet has no timestamp");
      av_packet_rescale_ts(pkt.get(), in->stream->time_base, tb);
      if (pkt->pts <= before)
        throw std::runtime_error("movie " + in->path + ": frames at or before the end of " + parts[i - 1] +
                                 " (segments must follow each other in time)");
      maxPts = std::max(maxPts, pkt->pts);
      out.add(std::move(pkt));
    }
  }
  out.finish();
}

}  // namespace

void concatMovies(const std::vector<std::string>& parts, const std::string& out) {
  if (parts.empty()) throw std::runtime_error("movie " + out + ": no segments to join");
  const std::string tmp = out + ".tmp";
  try {
    copyAll(parts, tmp);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, out, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw IoError("cannot rename " + tmp + " to " + out + ": " + describeErrno(ec.value()));
  }
}

MovieExtent probeMovie(const std::string& path) {
  Input in(path);
  MovieExtent e;
  std::int64_t first = std::numeric_limits<std::int64_t>::max(), last = std::numeric_limits<std::int64_t>::min();
  for (PacketPtr pkt = newPacket(); in.next(pkt.get()); av_packet_unref(pkt.get())) {
    if (pkt->pts == AV_NOPTS_VALUE) throw std::runtime_error("movie " + path + ": a packet has no timestamp");
    ++e.frames;
    first = std::min(first, pkt->pts);
    last = std::max(last, pkt->pts);
  }
  if (e.frames > 0) {
    const double tb = av_q2d(in.stream->time_base);
    e.firstSeconds = first * tb;
    e.lastSeconds = last * tb;
  }
  return e;
}

}  // namespace saw
