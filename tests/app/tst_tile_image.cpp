#include <QtTest>

#include "tile_image.h"

using namespace augmap;

class TstTileImage : public QObject {
    Q_OBJECT
private slots:
    void coloursFollowTheMergedMap() {
        QCOMPARE(cellColour(-1, 0, 0), palette::kUnknown);
        QCOMPARE(cellColour(10, 0, 0), palette::kFree);
        QCOMPARE(cellColour(80, 100, 0), palette::kOccupied);
        QCOMPARE(cellColour(10, 100, 100), palette::kAdded);
        QCOMPARE(cellColour(-1, 100, 100), palette::kAdded);
        QCOMPARE(cellColour(80, -100, -100), palette::kDeleted);
        QVERIFY(palette::kAdded != palette::kOccupied && palette::kDeleted != palette::kFree);
    }
    void topImageRowIsTheLastGridRow() {
        const GridInfo info{0.05, 0, 0, 4, 3};
        OccupancyGrid g(info, 0), h(info, 0);
        g.set(1, 2, 100);
        h.set(1, 2, 100);
        EditLayer u(0.05);
        u.set(info.toWorldCell({3, 0}), 100);
        const QImage img = renderTile(TiledGrid(g), TiledGrid(h), &u, info.bounds());
        QCOMPARE(img.size(), QSize(4, 3));
        QCOMPARE(img.pixel(1, 0), palette::kOccupied);  // grid row 2 -> image row 0
        QCOMPARE(img.pixel(3, 2), palette::kAdded);     // grid row 0 -> image row 2
        QCOMPARE(img.pixel(0, 1), palette::kFree);
    }
    void renderSubRectangle() {
        const GridInfo info{0.05, 0, 0, 600, 600};
        OccupancyGrid g(info, -1), h(info, 0);
        g.set(300, 290, 0);
        const QImage img = renderTile(TiledGrid(g), TiledGrid(h), nullptr, {256, 256, 512, 512});
        QCOMPARE(img.size(), QSize(256, 256));
        QCOMPARE(img.pixel(300 - 256, 511 - 290), palette::kFree);
        QCOMPARE(img.pixel(0, 0), palette::kUnknown);
    }
};

QTEST_GUILESS_MAIN(TstTileImage)
#include "tst_tile_image.moc"
