// SvgEngine: the paint engine behind SvgDevice. It declares every feature, so QPainter hands
// it untransformed primitives plus the state (pen, brush, transform), and it maps coordinates
// itself. Styles are formatted once per state change and repeated on each element.
#include "plot/svg_device.hpp"

#include <QBuffer>
#include <QFile>
#include <QImage>
#include <QPaintEngine>
#include <QPainterPath>
#include <QPixmap>
#include <QTextItem>
#include <charconv>
#include <cmath>

namespace sand::plot {

class SvgEngine final : public QPaintEngine {
 public:
  SvgEngine(QString path, QSize size)
      : QPaintEngine(AllFeatures), path_(std::move(path)), size_(size) {}
  using QPaintEngine::drawEllipse;
  using QPaintEngine::drawLines;
  using QPaintEngine::drawPoints;
  using QPaintEngine::drawPolygon;
  using QPaintEngine::drawRects;

  bool begin(QPaintDevice*) override {
    out_.clear();
    out_ +=
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" ";
    out_ += "width=\"" + QByteArray::number(size_.width()) + "\" height=\"" +
            QByteArray::number(size_.height()) + "\" viewBox=\"0 0 " +
            QByteArray::number(size_.width()) + " " + QByteArray::number(size_.height()) + "\">\n";
    style_dirty_ = true;
    return true;
  }
  bool end() override {
    out_ += "</svg>\n";
    QFile f(path_);
    ok_ = f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(out_) == out_.size();
    out_.clear();
    return ok_;
  }
  void updateState(const QPaintEngineState& st) override {
    const auto flags = st.state();
    if (flags & DirtyPen) pen_ = st.pen();
    if (flags & DirtyBrush) brush_ = st.brush();
    if (flags & DirtyTransform) xf_ = st.transform();
    if (flags & DirtyOpacity) opacity_ = st.opacity();
    if (flags & DirtyFont) font_ = st.font();
    style_dirty_ = true;
  }
  void drawPath(const QPainterPath& path) override {
    const QPainterPath p = xf_.map(path);
    out_ += "<path d=\"";
    for (int i = 0; i < p.elementCount(); ++i) {
      const QPainterPath::Element e = p.elementAt(i);
      if (e.isMoveTo())
        out_ += 'M';
      else if (e.isLineTo())
        out_ += 'L';
      else if (e.isCurveTo())
        out_ += 'C';
      else
        out_ += ' ';
      num(e.x), out_ += ' ', num(e.y), out_ += ' ';
    }
    out_ += "\" fill-rule=\"";
    out_ += path.fillRule() == Qt::WindingFill ? "nonzero" : "evenodd";
    out_ += '"';
    close(true);
  }
  void drawPolygon(const QPointF* pts, int n, PolygonDrawMode mode) override {
    out_ += mode == PolylineMode ? "<polyline points=\"" : "<polygon points=\"";
    for (int i = 0; i < n; ++i) {
      const QPointF q = xf_.map(pts[i]);
      num(q.x()), out_ += ',', num(q.y()), out_ += ' ';
    }
    out_ += '"';
    if (mode == OddEvenMode) out_ += " fill-rule=\"evenodd\"";
    close(mode != PolylineMode);
  }
  void drawLines(const QLineF* lines, int n) override {
    if (n <= 0) return;
    out_ += "<path d=\"";  // one element for a batch of lines
    for (int i = 0; i < n; ++i) {
      const QPointF a = xf_.map(lines[i].p1()), b = xf_.map(lines[i].p2());
      out_ += 'M', num(a.x()), out_ += ' ', num(a.y()), out_ += 'L', num(b.x()), out_ += ' ',
          num(b.y());
    }
    out_ += '"';
    close(false);
  }
  void drawEllipse(const QRectF& r) override {
    if (xf_.type() > QTransform::TxScale) {
      QPainterPath p;
      p.addEllipse(r);
      drawPath(p);
      return;
    }
    const QRectF m = xf_.mapRect(r);
    const bool circle = std::abs(m.width() - m.height()) < 1e-9 * (1.0 + m.width());
    out_ += circle ? "<circle cx=\"" : "<ellipse cx=\"";
    num(m.center().x()), out_ += "\" cy=\"", num(m.center().y());
    if (circle) {
      out_ += "\" r=\"", num(0.5 * m.width());
    } else {
      out_ += "\" rx=\"", num(0.5 * m.width()), out_ += "\" ry=\"", num(0.5 * m.height());
    }
    out_ += '"';
    close(true);
  }
  void drawRects(const QRectF* rects, int n) override {
    for (int i = 0; i < n; ++i) {
      const QPointF q[4] = {rects[i].topLeft(), rects[i].topRight(), rects[i].bottomRight(),
                            rects[i].bottomLeft()};
      drawPolygon(q, 4, OddEvenMode);
    }
  }
  void drawPoints(const QPointF* pts, int n) override {
    // A point is a dot of the pen's width, filled with the pen's colour.
    const double w = std::max(1.0, pen_.widthF()) * (pen_.isCosmetic() ? 1.0 : scale());
    out_ += "<path fill=\"none\" stroke-linecap=\"round\" stroke=\"" + colour(pen_.color()) +
            "\" stroke-width=\"";
    num(w);
    out_ += "\" d=\"";
    for (int i = 0; i < n; ++i) {
      const QPointF q = xf_.map(pts[i]);
      out_ += 'M', num(q.x()), out_ += ' ', num(q.y()), out_ += "h0";
    }
    out_ += "\"/>\n";
  }
  void drawTextItem(const QPointF& p, const QTextItem& ti) override {
    const QPointF q = xf_.map(p);
    const QFont f = ti.font();
    const double px = (f.pixelSize() > 0 ? f.pixelSize() : f.pointSizeF() * 96.0 / 72.0) * scale();
    out_ += "<text x=\"", num(q.x()), out_ += "\" y=\"", num(q.y()), out_ += "\" font-family=\"";
    out_ += f.family().toHtmlEscaped().toUtf8();
    out_ += "\" font-size=\"", num(px), out_ += "\" fill=\"" + colour(pen_.color()) + "\"";
    if (f.bold()) out_ += " font-weight=\"bold\"";
    out_ += '>';
    out_ += ti.text().toHtmlEscaped().toUtf8();
    out_ += "</text>\n";
  }
  void drawPixmap(const QRectF& r, const QPixmap& pm, const QRectF& sr) override {
    drawImage(r, pm.toImage(), sr, Qt::AutoColor);
  }
  void drawImage(const QRectF& r, const QImage& img, const QRectF& sr,
                 Qt::ImageConversionFlags) override {
    QByteArray png;
    QBuffer buf(&png);
    buf.open(QIODevice::WriteOnly);
    img.copy(sr.toAlignedRect()).save(&buf, "PNG");
    const QRectF m = xf_.mapRect(r);
    out_ += "<image x=\"", num(m.x()), out_ += "\" y=\"", num(m.y()), out_ += "\" width=\"",
        num(m.width());
    out_ += "\" height=\"", num(m.height()), out_ += "\" href=\"data:image/png;base64,";
    out_ += png.toBase64();
    out_ += "\"/>\n";
  }
  Type type() const override { return User; }
  bool ok() const { return ok_; }

 private:
  double scale() const { return std::sqrt(std::abs(xf_.determinant())); }
  static QByteArray colour(const QColor& c) { return c.name(QColor::HexRgb).toLatin1(); }
  void num(double v) {
    char buf[32];
    if (!std::isfinite(v)) v = 0.0;
    const auto r = std::to_chars(buf, buf + sizeof buf, std::round(v * 100.0) / 100.0,
                                 std::chars_format::general, 8);
    out_.append(buf, static_cast<int>(r.ptr - buf));
  }
  // Closes an element with the current style; `fill` is false for open lines.
  void close(bool fill) {
    if (style_dirty_) make_style();
    out_ += fill ? fill_style_ : line_style_;
    out_ += "/>\n";
  }
  void make_style() {
    style_dirty_ = false;
    QByteArray stroke;
    if (pen_.style() == Qt::NoPen || pen_.brush().style() == Qt::NoBrush) {
      stroke = " stroke=\"none\"";
    } else {
      const QColor c = pen_.color();
      const double w =
          pen_.widthF() <= 0.0 ? 1.0 : pen_.widthF() * (pen_.isCosmetic() ? 1.0 : scale());
      stroke =
          " stroke=\"" + colour(c) + "\" stroke-width=\"" + QByteArray::number(w, 'g', 4) + "\"";
      if (c.alpha() < 255)
        stroke += " stroke-opacity=\"" + QByteArray::number(c.alphaF(), 'g', 3) + "\"";
      if (pen_.capStyle() == Qt::RoundCap)
        stroke += " stroke-linecap=\"round\"";
      else if (pen_.capStyle() == Qt::SquareCap)
        stroke += " stroke-linecap=\"square\"";
      if (pen_.joinStyle() == Qt::RoundJoin) stroke += " stroke-linejoin=\"round\"";
      if (pen_.style() == Qt::DashLine)
        stroke += " stroke-dasharray=\"" + QByteArray::number(4 * w) + "," +
                  QByteArray::number(2 * w) + "\"";
      else if (pen_.style() == Qt::DotLine)
        stroke +=
            " stroke-dasharray=\"" + QByteArray::number(w) + "," + QByteArray::number(2 * w) + "\"";
    }
    QByteArray opacity;
    if (opacity_ < 1.0) opacity = " opacity=\"" + QByteArray::number(opacity_, 'g', 3) + "\"";
    QByteArray fill;
    QColor fc = brush_.color();
    if (brush_.style() == Qt::NoBrush) {
      fill = " fill=\"none\"";
    } else {
      if (brush_.gradient() && !brush_.gradient()->stops().isEmpty())
        fc = brush_.gradient()->stops().front().second;
      fill = " fill=\"" + colour(fc) + "\"";
      if (fc.alpha() < 255)
        fill += " fill-opacity=\"" + QByteArray::number(fc.alphaF(), 'g', 3) + "\"";
    }
    fill_style_ = fill + stroke + opacity;
    line_style_ = " fill=\"none\"" + stroke + opacity;
  }

  QString path_;
  QSize size_;
  QByteArray out_;
  QPen pen_;
  QBrush brush_;
  QTransform xf_;
  QFont font_;
  double opacity_ = 1.0;
  bool style_dirty_ = true;
  QByteArray fill_style_, line_style_;
  bool ok_ = false;
};

SvgDevice::SvgDevice(QString path, QSize size)
    : size_(size), engine_(std::make_unique<SvgEngine>(std::move(path), size)) {}
SvgDevice::~SvgDevice() = default;
QPaintEngine* SvgDevice::paintEngine() const {
  return engine_.get();
}
bool SvgDevice::ok() const {
  return engine_->ok();
}

int SvgDevice::metric(PaintDeviceMetric m) const {
  switch (m) {
    case PdmWidth:
      return size_.width();
    case PdmHeight:
      return size_.height();
    case PdmWidthMM:
      return qRound(size_.width() * 25.4 / 96.0);
    case PdmHeightMM:
      return qRound(size_.height() * 25.4 / 96.0);
    case PdmNumColors:
      return 0x7fffffff;
    case PdmDepth:
      return 32;
    case PdmDpiX:
    case PdmDpiY:
    case PdmPhysicalDpiX:
    case PdmPhysicalDpiY:
      return 96;
    case PdmDevicePixelRatio:
      return 1;
    case PdmDevicePixelRatioScaled:
      return static_cast<int>(QPaintDevice::devicePixelRatioFScale());
  }
  return 0;
}

}  // namespace sand::plot
