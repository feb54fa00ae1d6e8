/* MP4 movies through libavcodec/libavformat/libswscale: H.264 (libx264), yuv420p, BT.709 tags, one pts
 * per frame in the codec time base rescaled to the stream's, the encoder drained at the end, stream
 * parameters copied after the encoder is opened, +faststart. FFmpeg 5.1's doc/examples/encode_video.c and
 * muxing.c are the reference for this loop. */
#include "render.h"

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct colr_mp4 {
    char *path;       /* the file written (the caller's .part: the rules of output files are not render's) */
    int opened;       /* path was created: a movie not completed is removed */
    AVFormatContext *oc;
    AVStream *st;
    AVCodecContext *c;
    AVFrame *frame;
    AVPacket *pkt;
    struct SwsContext *sws;
    int64_t next_pts;
    int header_written;
};

static int averr(col_err *e, const char *path, const char *what, int rc)
{
    char buf[AV_ERROR_MAX_STRING_SIZE] = "";
    av_strerror(rc, buf, sizeof buf);
    return COL_FAIL(e, "%s: %s failed: %s", path, what, buf);
}

/* Send a frame (NULL: drain) and write every packet the encoder gives back. */
static int encode(colr_mp4 *m, AVFrame *f, col_err *e)
{
    int rc = avcodec_send_frame(m->c, f);
    if (rc < 0) return averr(e, m->path, "avcodec_send_frame", rc);
    for (;;) {
        rc = avcodec_receive_packet(m->c, m->pkt);
        if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return 0;
        if (rc < 0) return averr(e, m->path, "avcodec_receive_packet", rc);
        /* each frame lasts one tick: without it the muxer gives the last sample no duration and
         * players drop it */
        if (m->pkt->duration <= 0) m->pkt->duration = 1;
        av_packet_rescale_ts(m->pkt, m->c->time_base, m->st->time_base);
        m->pkt->stream_index = m->st->index;
        rc = av_interleaved_write_frame(m->oc, m->pkt); /* takes the packet's reference */
        if (rc < 0) return averr(e, m->path, "av_interleaved_write_frame", rc);
    }
}

static void mp4_free(colr_mp4 *m)
{
    if (!m) return;
    sws_freeContext(m->sws);
    av_frame_free(&m->frame);
    av_packet_free(&m->pkt);
    avcodec_free_context(&m->c);
    if (m->oc) {
        if (!(m->oc->oformat->flags & AVFMT_NOFILE)) avio_closep(&m->oc->pb);
        avformat_free_context(m->oc);
    }
    if (m->opened) remove(m->path); /* not completed */
    free(m->path);
    free(m);
}

int colr_mp4_open(colr_mp4 **out, const char *path, int w, int h, int fps, int crf, const char *preset, col_err *e)
{
    *out = NULL;
    if (w <= 0 || h <= 0 || (w & 1) || (h & 1)) return COL_FAIL(e, "%s: movie size %dx%d must be positive and even", path, w, h);
    if (fps < 1 || fps > 240) return COL_FAIL(e, "%s: fps %d out of range (1..240)", path, fps);
    colr_mp4 *m = calloc(1, sizeof *m);
    if (!m) return COL_FAIL(e, "out of memory");
    if (!(m->path = strdup(path))) {
        free(m);
        return COL_FAIL(e, "out of memory");
    }
    av_log_set_level(AV_LOG_ERROR);
    /* the muxer's own name is path too: +faststart reopens it to move the index to the front */
    const char *part = m->path;
    int rc = avformat_alloc_output_context2(&m->oc, NULL, "mp4", part);
    if (rc < 0 || !m->oc) {
        mp4_free(m);
        return averr(e, path, "avformat_alloc_output_context2", rc);
    }
    const AVCodec *codec = avcodec_find_encoder_by_name("libx264");
    if (!codec) {
        mp4_free(m);
        return COL_FAIL(e, "%s: libavcodec has no libx264 encoder (Debian's libavcodec59 has it)", path);
    }
    m->st = avformat_new_stream(m->oc, NULL);
    m->c = avcodec_alloc_context3(codec);
    m->pkt = av_packet_alloc();
    m->frame = av_frame_alloc();
    if (!m->st || !m->c || !m->pkt || !m->frame) {
        mp4_free(m);
        return COL_FAIL(e, "%s: out of memory setting up the encoder", path);
    }
    AVCodecContext *c = m->c;
    c->width = w, c->height = h;
    c->time_base = (AVRational){1, fps};
    c->framerate = (AVRational){fps, 1};
    c->gop_size = 2 * fps;
    c->pix_fmt = AV_PIX_FMT_YUV420P;
    c->color_primaries = AVCOL_PRI_BT709;
    c->color_trc = AVCOL_TRC_BT709;
    c->colorspace = AVCOL_SPC_BT709;
    c->color_range = AVCOL_RANGE_MPEG;
    if (m->oc->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    char crfs[16];
    snprintf(crfs, sizeof crfs, "%d", crf);
    if ((rc = av_opt_set(c->priv_data, "crf", crfs, 0)) < 0 || (rc = av_opt_set(c->priv_data, "preset", preset, 0)) < 0) {
        mp4_free(m);
        return averr(e, path, "setting crf/preset", rc);
    }
    if ((rc = avcodec_open2(c, codec, NULL)) < 0) {
        mp4_free(m);
        return averr(e, path, "avcodec_open2 (libx264)", rc);
    }
    /* after the encoder is open, so that extradata (SPS/PPS) is there */
    if ((rc = avcodec_parameters_from_context(m->st->codecpar, c)) < 0) {
        mp4_free(m);
        return averr(e, path, "avcodec_parameters_from_context", rc);
    }
    m->st->time_base = c->time_base;
    m->frame->format = c->pix_fmt, m->frame->width = w, m->frame->height = h;
    m->frame->color_primaries = c->color_primaries, m->frame->color_trc = c->color_trc;
    m->frame->colorspace = c->colorspace, m->frame->color_range = c->color_range;
    if ((rc = av_frame_get_buffer(m->frame, 0)) < 0) {
        mp4_free(m);
        return averr(e, path, "av_frame_get_buffer", rc);
    }
    m->sws = sws_getContext(w, h, AV_PIX_FMT_RGB24, w, h, AV_PIX_FMT_YUV420P, SWS_BICUBIC, NULL, NULL, NULL);
    if (!m->sws) {
        mp4_free(m);
        return COL_FAIL(e, "%s: sws_getContext failed", path);
    }
    /* RGB (full range) to BT.709 limited-range YUV, matching the stream's tags */
    sws_setColorspaceDetails(m->sws, sws_getCoefficients(SWS_CS_ITU709), 1, sws_getCoefficients(SWS_CS_ITU709), 0, 0,
                             1 << 16, 1 << 16);
    if ((rc = avio_open(&m->oc->pb, part, AVIO_FLAG_WRITE)) < 0) {
        const int r = averr(e, part, "avio_open", rc); /* before mp4_free: part is m's */
        mp4_free(m);
        return r;
    }
    m->opened = 1; /* from here on mp4_free removes it */
    /* the mark of colony's movies (col_out_mp4_is_ours: a movie colony made may be made again without --force) */
    av_dict_set(&m->oc->metadata, "comment", "colony: frames of colony runs", 0);
    AVDictionary *opts = NULL;
    av_dict_set(&opts, "movflags", "+faststart", 0);
    rc = avformat_write_header(m->oc, &opts);
    av_dict_free(&opts);
    if (rc < 0) {
        const int r = averr(e, part, "avformat_write_header", rc);
        mp4_free(m);
        return r;
    }
    m->header_written = 1;
    *out = m;
    return 0;
}

int colr_mp4_add(colr_mp4 *m, const colr_image *im, col_err *e)
{
    if (im->w != m->c->width || im->h != m->c->height)
        return COL_FAIL(e, "%s: frame %dx%d differs from the movie's %dx%d", m->path, im->w, im->h, m->c->width, m->c->height);
    int rc = av_frame_make_writable(m->frame);
    if (rc < 0) return averr(e, m->path, "av_frame_make_writable", rc);
    const uint8_t *src[1] = {im->rgb};
    const int stride[1] = {3 * im->w};
    sws_scale(m->sws, src, stride, 0, im->h, m->frame->data, m->frame->linesize);
    m->frame->pts = m->next_pts++;
    return encode(m, m->frame, e);
}

int colr_mp4_close(colr_mp4 *m, col_err *e)
{
    if (!m) return 0;
    int rc = 0;
    if (m->header_written) {
        rc = encode(m, NULL, e); /* drain the encoder */
        int r2 = av_write_trailer(m->oc);
        if (rc == 0 && r2 < 0) rc = averr(e, m->path, "av_write_trailer", r2);
        r2 = avio_closep(&m->oc->pb); /* the last bytes reach the file here: a full disk shows now */
        if (rc == 0 && r2 < 0) rc = averr(e, m->path, "writing (avio_closep)", r2);
        if (rc == 0) m->opened = 0; /* complete: kept */
    }
    mp4_free(m);
    return rc;
}

void colr_mp4_abort(colr_mp4 *m)
{
    mp4_free(m);
}
