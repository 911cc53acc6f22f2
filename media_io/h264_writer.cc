#include "media_io/h264_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace testbed::media_io::plugin {

std::unique_ptr<H264Writer> H264Writer::open(const std::string& file, double fps, int width,
                                             int height) {
  if (!(fps > 0.0) || width <= 0 || height <= 0) return nullptr;
  av_log_set_level(AV_LOG_ERROR);  // x264's banner and statistics are not errors
  std::unique_ptr<H264Writer> w(new H264Writer());
  w->width_ = width;
  w->height_ = height;
  if (avformat_alloc_output_context2(&w->format_, nullptr, "mp4", file.c_str()) < 0) {
    return nullptr;
  }
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (codec == nullptr) return nullptr;
  w->stream_ = avformat_new_stream(w->format_, nullptr);
  w->encoder_ = avcodec_alloc_context3(codec);
  if (w->stream_ == nullptr || w->encoder_ == nullptr) return nullptr;
  AVCodecContext* enc = w->encoder_;
  enc->width = width;
  enc->height = height;
  enc->pix_fmt = AV_PIX_FMT_YUV420P;
  enc->framerate = av_d2q(fps, 1000000);
  enc->time_base = av_inv_q(enc->framerate);
  // No B-frames: with them the first packets' decode times go negative, and the MP4's edit list
  // that shifts them back is not honoured by every reader (OpenCV's dropped a frame).
  enc->max_b_frames = 0;
  if ((w->format_->oformat->flags & AVFMT_GLOBALHEADER) != 0) {
    enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  AVDictionary* options = nullptr;
  av_dict_set(&options, "preset", "veryfast", 0);
  av_dict_set(&options, "crf", "23", 0);
  av_dict_set(&options, "threads", "1", 0);
  const int opened = avcodec_open2(enc, codec, &options);
  av_dict_free(&options);
  if (opened < 0) return nullptr;
  if (avcodec_parameters_from_context(w->stream_->codecpar, enc) < 0) return nullptr;
  w->stream_->time_base = enc->time_base;
  if (avio_open(&w->format_->pb, file.c_str(), AVIO_FLAG_WRITE) < 0) return nullptr;
  if (avformat_write_header(w->format_, nullptr) < 0) return nullptr;
  w->header_written_ = true;
  w->frame_ = av_frame_alloc();
  w->packet_ = av_packet_alloc();
  if (w->frame_ == nullptr || w->packet_ == nullptr) return nullptr;
  w->frame_->format = enc->pix_fmt;
  w->frame_->width = width;
  w->frame_->height = height;
  if (av_frame_get_buffer(w->frame_, 0) < 0) return nullptr;
  // BT.601 limited range, swscale's default: what cv::VideoWriter's FFmpeg backend writes too.
  w->bgr_to_yuv_ = sws_getContext(width, height, AV_PIX_FMT_BGR24, width, height,
                                  AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr);
  if (w->bgr_to_yuv_ == nullptr) return nullptr;
  return w;
}

void H264Writer::write(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3 || bgr.cols != width_ || bgr.rows != height_) return;
  if (av_frame_make_writable(frame_) < 0) return;
  const uint8_t* source[1] = {bgr.data};
  const int source_stride[1] = {static_cast<int>(bgr.step[0])};
  sws_scale(bgr_to_yuv_, source, source_stride, 0, height_, frame_->data, frame_->linesize);
  frame_->pts = next_pts_++;
  if (avcodec_send_frame(encoder_, frame_) == 0) drain();
}

void H264Writer::drain() {
  while (avcodec_receive_packet(encoder_, packet_) == 0) {
    // Every frame lasts one period (the encoder's time base). Without it the last frame has no
    // duration, the file's duration is one frame short, and OpenCV's reader stops a frame early.
    if (packet_->duration == 0) packet_->duration = 1;
    av_packet_rescale_ts(packet_, encoder_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    av_interleaved_write_frame(format_, packet_);  // takes the packet's reference
  }
}

H264Writer::~H264Writer() {
  if (header_written_ && encoder_ != nullptr && packet_ != nullptr) {
    avcodec_send_frame(encoder_, nullptr);  // flush: the encoder holds frames back
    drain();
    av_write_trailer(format_);
  }
  sws_freeContext(bgr_to_yuv_);
  av_packet_free(&packet_);
  av_frame_free(&frame_);
  avcodec_free_context(&encoder_);
  if (format_ != nullptr) {
    if (format_->pb != nullptr) avio_closep(&format_->pb);
    avformat_free_context(format_);
  }
}

}  // namespace testbed::media_io::plugin
