// The renderer's pixels on known tiny scenes (both paths), colouring, picking, SVG export.
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "frame.hpp"
#include "gui_scenes.hpp"
#include "palette.hpp"
#include "picking.hpp"
#include "renderer.hpp"
#include "view_export.hpp"

using namespace sand::gui;

namespace {
FramePtr frame_of(const dem::Scene& scene) {
  dem::Simulation sim(scene);
  return capture_frame(sim, FrameStats{});
}
Camera camera64() {
  Camera c;
  c.cx = c.cy = 0, c.scale = 10, c.width = c.height = 64;  // the unit disc is 10 px in radius
  return c;
}
DrawOptions plain(ColourMode m = ColourMode::Material) {
  DrawOptions o;
  o.orientation = false, o.legend = false, o.colour = m;
  return o;
}
}  // namespace

class TestRender : public QObject {
  Q_OBJECT
 private slots:
  void a_disc_is_drawn_where_it_is_with_its_colour() {
    const FramePtr f = frame_of(*guitest::unit_disc());
    QImage img(64, 64, QImage::Format_RGB32);
    render_image(img, *f, camera64(), plain(), Overlay{});
    const QRgb disc = material_colour(0);
    QCOMPARE(img.pixel(32, 32), disc);              // the centre
    QCOMPARE(img.pixel(32 + 5, 32 - 5), disc);      // well inside
    QCOMPARE(img.pixel(2, 2), kBackground);         // a corner
    QCOMPARE(img.pixel(32 + 12, 32), kBackground);  // just outside the rim (r = 10 px)
    QCOMPARE(img.pixel(32, 32 + 12), kBackground);
    // The rim is the darker outline, antialiased into the background.
    const QRgb rim = img.pixel(32 + 9, 32);
    QVERIFY(rim != disc && rim != kBackground);
  }

  void the_painter_path_draws_the_same_disc() {
    const FramePtr f = frame_of(*guitest::unit_disc());
    QImage img(64, 64, QImage::Format_ARGB32_Premultiplied);
    {
      QPainter p(&img);
      render_painter(p, *f, camera64(), plain(), Overlay{});
    }
    QCOMPARE(img.pixel(32, 32), material_colour(0));
    QCOMPARE(img.pixel(2, 2), kBackground);
    QCOMPARE(img.pixel(32 + 12, 32), kBackground);
  }

  void the_camera_moves_the_picture() {
    const FramePtr f = frame_of(*guitest::unit_disc());
    Camera c = camera64();
    c.cx = 2.0;  // the disc is now 20 px left of the centre
    QImage img(64, 64, QImage::Format_RGB32);
    render_image(img, *f, c, plain(), Overlay{});
    QCOMPARE(img.pixel(12, 32), material_colour(0));
    QCOMPARE(img.pixel(32, 32), kBackground);
    const dem::Vec2 w = c.to_world(QPointF(12.0, 32.0));
    QVERIFY(std::abs(w.x) < 0.1 && std::abs(w.y) < 0.1);
  }

  void sub_pixel_discs_still_show() {
    const FramePtr f = frame_of(*guitest::unit_disc());
    Camera c = camera64();
    c.scale = 0.2;  // 0.2 px in radius
    QImage img(64, 64, QImage::Format_RGB32);
    render_image(img, *f, c, plain(), Overlay{});
    QVERIFY(img.pixel(32, 32) != kBackground);
    QCOMPARE(img.pixel(30, 32), kBackground);
  }

  void walls_and_layers_draw() {
    const FramePtr f = frame_of(*guitest::three_discs());
    Camera c;
    c.width = 200, c.height = 120;
    c.fit(f->bounds);
    QImage img(200, 120, QImage::Format_RGB32);
    DrawOptions o = plain();
    o.blocks = false;
    render_image(img, *f, c, o, Overlay{});
    const QPointF floor_mid = c.to_pixel(0.5, 0.0);
    QVERIFY(qGray(img.pixel(floor_mid.toPoint())) < 120);  // the floor is a dark line
    // Every layer at once renders without trouble and draws the links.
    o.blocks = o.links = o.force_chains = o.velocities = o.displacements = o.resultants = o.legend =
        true;
    const RenderStats st = render_image(img, *f, c, o, Overlay{});
    QCOMPARE(st.blocks_drawn, 3);
    QVERIFY(st.links_drawn >= 3);
  }

  void polygons_are_drawn_from_their_outline_and_angle() {
    // A hand-made frame with one square of side 2 m, turned by 45 degrees, so its corner points
    // along +x (2^0.5 m = 14 px from the centre).
    Frame f;
    f.x = {0}, f.y = {0}, f.x0 = f.x, f.y0 = f.y, f.vx = {0}, f.vy = {0}, f.fx = {0}, f.fy = {0};
    f.angle = {std::acos(-1.0) / 4}, f.radius = {std::sqrt(2.0)}, f.material = {0}, f.id = {0};
    f.kind = {static_cast<std::uint8_t>(dem::BlockKind::Polygon)};
    f.shapes = std::make_shared<PolygonShapes>(PolygonShapes{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}});
    QImage img(64, 64, QImage::Format_RGB32);
    render_image(img, f, camera64(), plain(), Overlay{});
    QCOMPARE(img.pixel(32, 32), material_colour(0));
    QCOMPARE(img.pixel(32 + 12, 32), material_colour(0));  // towards the corner: inside
    QCOMPARE(img.pixel(32 + 9, 32 - 9), kBackground);      // off the middle of a side: outside
  }

  void a_simulated_polygon_is_drawn_with_the_engines_outline() {
    // A diamond (a square turned 45 degrees, corners 1.4 m from its centre at (0.5, 0)), given by
    // world vertices with a collinear extra vertex the engine drops; the frame's outline is the
    // engine's, so the drawn corners are the scene's corners.
    dem::Scene s;
    dem::Material m;
    m.name = "rock", m.density = 2650, m.kn = 1e6;
    s.add_material(m);
    s.settings.gravity = {0, 0};
    dem::BlockSpec b;
    b.kind = dem::BlockKind::Polygon;
    b.vertices = {{1.9, 0}, {0.5, 1.4}, {-0.2, 0.7}, {-0.9, 0}, {0.5, -1.4}};
    b.position = {0.5, 0}, b.radius = 1.4;
    s.add_block(b);
    dem::Simulation sim(s);
    FrameStats st;
    st.shapes = polygon_shapes(sim);
    const FramePtr f = capture_frame(sim, st);
    QVERIFY(f->shapes);
    const auto& outline = (*f->shapes)[0];
    QCOMPARE(static_cast<int>(outline.size()), 4);  // the collinear vertex is gone
    for (const dem::Vec2& v : outline) {  // every drawn corner is one of the scene's corners
      const dem::Vec2 w{f->x[0] + v.x * std::cos(f->angle[0]) - v.y * std::sin(f->angle[0]),
                        f->y[0] + v.x * std::sin(f->angle[0]) + v.y * std::cos(f->angle[0])};
      double best = 1e9;
      for (const dem::Vec2& c : b.vertices) best = std::min(best, dem::norm(w - c));
      QVERIFY(best < 1e-12);
    }
    QImage img(64, 64, QImage::Format_RGB32);
    Camera c = camera64();
    c.cx = 0.5;
    render_image(img, *f, c, plain(), Overlay{});
    QCOMPARE(img.pixel(32 + 12, 32), material_colour(0));  // towards the +x corner: inside
    QCOMPARE(img.pixel(32 + 9, 32 - 9), kBackground);      // off the middle of a side: outside
  }

  void colours_by_speed_and_by_stratigraphy_band() {
    Frame f;
    f.x = {0, 1, 2}, f.y = {0, 0, 0}, f.x0 = f.x, f.y0 = {0.0, 0.5, 1.0};
    f.vx = {0.0, 1.0, 0.5}, f.vy = {0, 0, 0};
    f.material = {0, 0, 0};
    DrawOptions o;
    o.colour = ColourMode::Strata, o.strata_bands = 2;
    Colouring c = colour_blocks(f, o);
    QCOMPARE(c.index[0], std::uint16_t{0});
    QCOMPARE(c.index[1], std::uint16_t{1});  // mid-height goes to the upper band
    QCOMPARE(c.index[2], std::uint16_t{1});
    QVERIFY(c.table[0] != c.table[1]);
    o.colour = ColourMode::Speed;
    c = colour_blocks(f, o);
    QVERIFY(c.index[0] < c.index[2] && c.index[2] < c.index[1]);
    QCOMPARE(c.table[c.index[0]], c.table[0]);
  }

  void clicking_finds_blocks_and_walls() {
    const FramePtr f = frame_of(*guitest::three_discs());
    QCOMPARE(pick_block(*f, {0.2, 0.05}, 0.001), 2);
    QCOMPARE(pick_block(*f, {0.0, 0.5}, 0.001), -1);
    QCOMPARE(pick_wall(*f, {0.5, 0.001}, 0.01), 0);
    QCOMPARE(pick_wall(*f, {1.0005, 0.5}, 0.01), 2);
    QCOMPARE(pick_wall(*f, {0.0, 0.5}, 0.01), -1);
  }

  void export_writes_png_and_svg() {
    QTemporaryDir dir;
    const FramePtr f = frame_of(*guitest::unit_disc());
    const QString png = dir.filePath(QStringLiteral("v.png")),
                  svg = dir.filePath(QStringLiteral("v.svg"));
    QVERIFY(export_png(png, *f, camera64(), plain(), Overlay{}));
    QCOMPARE(QImage(png).pixel(32, 32), material_colour(0));
    DrawOptions o = plain();
    o.legend = true;
    QVERIFY(export_svg(svg, *f, camera64(), o, Overlay{}));
    QFile file(svg);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    QVERIFY(text.startsWith("<?xml"));
    QVERIFY(text.contains("<circle cx=\"32\" cy=\"32\" r=\"10\""));
    QVERIFY(text.contains(QColor::fromRgb(material_colour(0)).name().toLatin1()));
    QVERIFY(text.contains("<text"));  // the legend's labels
    QVERIFY(text.trimmed().endsWith("</svg>"));
  }
};

QTEST_MAIN(TestRender)
#include "test_gui_render.moc"
