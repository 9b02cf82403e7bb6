#include "render/movie_encoder.h"
#include "render/av_error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "render/io_error.h"
#include "render/write_faults.h"

namespace saw {

struct MovieEncoder::Impl {
  std::string path, tmpPath, codecName;
  RenderLog log;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::int64_t frames = 0, lastPts = -1;
  bool open = false, droppedReported = false;
  bool writeFailed = false;  // the last encode() failed writing the file, not encoding

  void say(const std::string& m) const {
    if (log) log(m);
  }
  [[noreturn]] void fail(const std::string& what, int code) {
    release();
    throw std::runtime_error("movie " + path + ": " + what + (code ? ": " + avError(code) : std::string()));
  }
  // A failure to write the file: nothing of it is worth keeping, the temporary file goes.
  [[noreturn]] void failWrite(const std::string& what, int code) {
    release();
    std::error_code ec;
    std::filesystem::remove(tmpPath, ec);
    throw IoError("cannot write movie " + path + ": " + what + (code ? ": " + avError(code) : std::string()));
  }
  // Send one frame (or nullptr to flush) and write every packet the encoder hands back.
  int encode(AVFrame* f) {
    int rc = avcodec_send_frame(codec, f);
    if (rc < 0) return rc;
    while ((rc = avcodec_receive_packet(codec, packet)) >= 0) {
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(format, packet);
      if (rc < 0) {
        writeFailed = true;
        return rc;
      }
    }
    return rc == AVERROR(EAGAIN) || rc == AVERROR_EOF ? 0 : rc;
  }
  void release() {
    if (format && format->pb) avio_closep(&format->pb);
    avformat_free_context(format);
    format = nullptr;
    avcodec_free_context(&codec);
    sws_freeContext(sws);
    sws = nullptr;
    av_frame_free(&frame);
    av_packet_free(&packet);
    open = false;
  }
};

MovieEncoder::MovieEncoder(const std::string& path, const MovieSettings& s, RenderLog log)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.tmpPath = path + ".tmp";
  m.log = std::move(log);
  const int width = s.width & ~1, height = s.height & ~1;
  if (width < 2 || height < 2) throw std::runtime_error("movie " + path + ": frame size too small");
  if (!(s.frameRate > 0)) throw std::runtime_error("movie " + path + ": frame rate must be positive");

  // libav prints encoder statistics at the info level; only errors reach stderr (the level is global).
  av_log_set_level(AV_LOG_ERROR);

  // Encoder: the requested one, else MPEG-4 part 2 (always built into libavcodec).
  const AVCodec* codec = avcodec_find_encoder_by_name(s.codec.c_str());
  if (!codec) {
    codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    if (!codec) throw std::runtime_error("movie " + path + ": neither " + s.codec + " nor mpeg4 is available");
    m.say("movie: encoder " + s.codec + " not available in this libavcodec; falling back to MPEG-4 part 2 "
          "(mpeg4) in MP4 — install libx264 support for smaller H.264 files");
  }
  m.codecName = codec->name;

  // Container and stream.
  int rc = avformat_alloc_output_context2(&m.format, nullptr, "mp4", m.tmpPath.c_str());
  if (rc < 0 || !m.format) m.fail("cannot create the MP4 muxer", rc);
  m.stream = avformat_new_stream(m.format, nullptr);
  m.codec = avcodec_alloc_context3(codec);
  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (!m.stream || !m.codec || !m.frame || !m.packet) m.fail("out of memory", 0);

  // Codec: yuv420p at an even size, one tick per frame on a rational approximation of the rate.
  const AVRational rate = av_d2q(s.frameRate, 65535);
  m.codec->width = width;
  m.codec->height = height;
  m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  m.codec->time_base = av_inv_q(rate);
  m.codec->framerate = rate;
  m.codec->gop_size = std::max(1, static_cast<int>(std::lround(2 * s.frameRate)));
  m.codec->max_b_frames = codec->id == AV_CODEC_ID_MPEG4 ? 0 : 2;
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (codec->id == AV_CODEC_ID_H264) {
    av_opt_set(m.codec->priv_data, "preset", s.preset.c_str(), 0);
    av_opt_set_double(m.codec->priv_data, "crf", std::clamp(s.quality, 0, 51), 0);
  } else {
    // CRF 23 ~ qscale 4; CRF 51 ~ qscale 31.
    const int q = std::clamp(static_cast<int>(std::lround((s.quality - 11) / 3.0)), 2, 31);
    m.codec->flags |= AV_CODEC_FLAG_QSCALE;
    m.codec->global_quality = FF_QP2LAMBDA * q;
  }
  rc = avcodec_open2(m.codec, codec, nullptr);
  if (rc < 0) m.fail("cannot open encoder " + m.codecName, rc);
  rc = avcodec_parameters_from_context(m.stream->codecpar, m.codec);
  if (rc < 0) m.fail("cannot set stream parameters", rc);
  m.stream->time_base = m.codec->time_base;
  m.stream->avg_frame_rate = rate;

  // File: the header now, the index at the front on finish (faststart) for streaming playback.
  rc = avio_open(&m.format->pb, m.tmpPath.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) m.failWrite("cannot open " + m.tmpPath, rc);
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);
  // A movie segment that starts at frame k > 0 (a run resumed from a checkpoint) records the start
  // as an edit list entry in the movie timescale (1000 by default): 1/1000 s rounding would move its
  // frames off the k / frameRate grid. The track's own timescale (the muxer doubles the time base
  // denominator until it reaches 10000) keeps the start exact.
  int timescale = m.stream->time_base.den;
  while (timescale < 10000) timescale *= 2;
  av_dict_set_int(&options, "movie_timescale", timescale, 0);
  rc = avformat_write_header(m.format, &options);
  av_dict_free(&options);
  if (rc < 0) m.failWrite("the MP4 header", rc);

  // Pixel conversion RGB24 -> yuv420p, and the reusable frame.
  m.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                         nullptr, nullptr, nullptr);
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = width;
  m.frame->height = height;
  if (!m.sws || av_frame_get_buffer(m.frame, 0) < 0) m.fail("cannot set up the pixel conversion", 0);
  m.open = true;
}

MovieEncoder::~MovieEncoder() {
  try {
    finish();
  } catch (...) {
    // A destructor must not throw; finish() already logged what went wrong.
  }
}

void MovieEncoder::addFrame(const Image& img, std::int64_t k) {
  Impl& m = *impl_;
  if (!m.open) throw std::runtime_error("movie " + m.path + ": frame added after finish()");
  if (k <= m.lastPts) {
    if (!m.droppedReported) m.say("movie: frame index did not increase; dropping repeated frames");
    m.droppedReported = true;
    return;
  }
  if (img.width < m.codec->width || img.height < m.codec->height)
    throw std::runtime_error("movie " + m.path + ": frame smaller than the movie size");
  int rc = av_frame_make_writable(m.frame);
  if (rc < 0) throw std::runtime_error("movie " + m.path + ": " + avError(rc));
  const std::uint8_t* src[1] = {img.rgb.data()};
  const int stride[1] = {img.width * 3};
  sws_scale(m.sws, src, stride, 0, m.codec->height, m.frame->data, m.frame->linesize);
  m.frame->pts = k;
  m.writeFailed = false;
  rc = m.encode(m.frame);
  if (rc < 0 && m.writeFailed) m.failWrite("frame " + std::to_string(k), rc);
  if (rc < 0) throw std::runtime_error("movie " + m.path + ": encoding failed: " + avError(rc));
  if (m.frames >= 1 && writeFailureInjected(m.path)) m.failWrite("frame " + std::to_string(k), AVERROR(ENOSPC));
  m.lastPts = k;
  ++m.frames;
}

bool MovieEncoder::finish() {
  Impl& m = *impl_;
  if (!m.open) return false;
  const std::int64_t frames = m.frames;
  // Flush the encoder's delayed frames, write the index, close and publish the file.
  int rc = frames > 0 ? m.encode(nullptr) : 0;
  if (rc >= 0 && frames > 0) rc = av_write_trailer(m.format);
  if (rc >= 0 && m.format->pb) rc = m.format->pb->error;
  if (rc >= 0 && m.format->pb) rc = avio_closep(&m.format->pb);
  if (frames == 0) {
    m.release();
    std::error_code ec;
    std::filesystem::remove(m.tmpPath, ec);
    m.say("movie: no frames were rendered; " + m.path + " not written");
    return false;
  }
  if (rc < 0) m.failWrite("finalising " + m.tmpPath, rc);
  m.release();
  std::error_code ec;
  std::filesystem::rename(m.tmpPath, m.path, ec);
  if (ec) {
    std::filesystem::remove(m.tmpPath, ec);
    throw IoError("cannot rename " + m.tmpPath + " to " + m.path + ": " + describeErrno(ec.value()));
  }
  return true;
}

void MovieEncoder::discard() {
  Impl& m = *impl_;
  if (!m.open) return;
  m.release();
  std::error_code ec;
  std::filesystem::remove(m.tmpPath, ec);
}

bool MovieEncoder::finishAs(const std::string& finalPath) {
  if (impl_->open) impl_->path = finalPath;
  return finish();
}

std::int64_t MovieEncoder::framesWritten() const { return impl_->frames; }
const std::string& MovieEncoder::codecName() const { return impl_->codecName; }
const std::string& MovieEncoder::path() const { return impl_->path; }

}  // namespace saw
