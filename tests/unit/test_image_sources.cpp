// Image sources on small data sets written here in each layout: frame order,
// timestamps, ground-truth association, the grey conversion, the size
// policy, and errors that name the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/shared_data.h"
#include "vp/camera/image_source.h"

namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("slamvp-source-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A colour image whose content depends on `k`.
cv::Mat colour(int w, int h, int k) {
  cv::Mat m(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      m.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uint8_t>(x * 3 + k), static_cast<uint8_t>(y * 5),
                    static_cast<uint8_t>(x + y + 40 * k));
  return m;
}

vp::CameraConfig camera(const std::string& kind, const fs::path& path, int w = 64, int h = 48) {
  vp::CameraConfig c;
  c.width = static_cast<uint64_t>(w);
  c.height = static_cast<uint64_t>(h);
  c.source.kind = kind;
  c.source.path = path.string();
  return c;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// root/sequences/05/image_0/00000N<extension>: two 64 x 48 frames of grey 0 and 10.
fs::path kitti_sequence(const fs::path& root, const char* extension) {
  const fs::path seq = root / "sequences" / "05";
  fs::create_directories(seq / "image_0");
  for (int i = 0; i < 2; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d%s", i, extension);
    cv::imwrite((seq / "image_0" / name).string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(10 * i)));
  }
  return seq;
}

}  // namespace

TEST(ImageSources, AFolderGivesItsImagesInNameOrderConvertedAsImreadGrayscale) {
  const fs::path dir = fresh("folder");
  cv::imwrite((dir / "b.png").string(), colour(64, 48, 2));
  cv::imwrite((dir / "a.png").string(), colour(64, 48, 1));
  cv::imwrite((dir / "c.pgm").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(77)));
  write(dir / "notes.txt", "not an image");
  auto source = vp::make_image_source(camera("folder", dir), "/", 1);
  ASSERT_EQ(source->count(), 3u);
  const vp::SourceFrame f0 = source->frame(0, 0.0), f2 = source->frame(2, 0.5);
  EXPECT_EQ(f0.origin, (dir / "a.png").string());
  EXPECT_TRUE(same(f0.grey, cv::imread((dir / "a.png").string(), cv::IMREAD_GRAYSCALE)));
  EXPECT_EQ(f2.grey.at<uint8_t>(10, 10), 77);
  EXPECT_FALSE(f0.pose);
  EXPECT_DOUBLE_EQ(f2.stamp, 0.5);  // no time of its own: the frame's start
}

TEST(ImageSources, TheSizePolicyErrorsResizesOrCrops) {
  const fs::path dir = fresh("size");
  const std::string file = (dir / "big.png").string();
  cv::imwrite(file, colour(100, 80, 0));
  const cv::Mat grey = cv::imread(file, cv::IMREAD_GRAYSCALE);
  vp::CameraConfig c = camera("folder", dir);
  auto source = vp::make_image_source(c, "/", 1);
  EXPECT_EQ(error_of([&] { source->frame(0, 0); }),
            file +
                ": image is 100x80, the camera is 64x48 (camera.source.size_policy: error; "
                "resize or crop would fit it)");
  c.source.size_policy = "resize";
  cv::Mat resized;
  cv::resize(grey, resized, cv::Size(64, 48), 0, 0, cv::INTER_AREA);
  EXPECT_TRUE(same(vp::make_image_source(c, "/", 1)->frame(0, 0).grey, resized));
  c.source.size_policy = "crop";
  EXPECT_TRUE(
      same(vp::make_image_source(c, "/", 1)->frame(0, 0).grey, grey(cv::Rect(18, 16, 64, 48))));
  c.width = 128;
  EXPECT_NE(
      error_of([&] { vp::make_image_source(c, "/", 1)->frame(0, 0); }).find("too small to crop"),
      std::string::npos);
}

TEST(ImageSources, TumAssociatesGroundTruthAndDepthByTimestamp) {
  const fs::path dir = fresh("tum");
  for (int i = 0; i < 3; ++i) {
    cv::imwrite((dir / "rgb" / (std::to_string(i) + ".png")).string(),
                (fs::create_directories(dir / "rgb"), colour(64, 48, i)));
    cv::imwrite(
        (dir / "depth" / (std::to_string(i) + ".png")).string(),
        (fs::create_directories(dir / "depth"), cv::Mat(48, 64, CV_16UC1, cv::Scalar(5000 + i))));
  }
  write(dir / "rgb.txt",
        "# color images\n# file: 'x.bag'\n# timestamp filename\n"
        "1.000 rgb/0.png\n1.050 rgb/1.png\n1.100 rgb/2.png\n");
  write(dir / "depth.txt", "1.004 depth/0.png\n1.061 depth/1.png\n1.300 depth/2.png\n");
  write(dir / "groundtruth.txt",
        "# ground truth\n1.001 1 2 3 0 0 0 1\n1.049 4 5 6 0 0 0.7071068 0.7071068\n"
        "1.2 7 8 9 0 0 0 1\n");
  // A relative path is relative to the scenario file's folder.
  auto source = vp::make_image_source(camera("tum", dir.filename()), dir.parent_path().string(), 1);
  ASSERT_EQ(source->count(), 3u);
  const vp::SourceFrame f0 = source->frame(0, 0), f1 = source->frame(1, 0),
                        f2 = source->frame(2, 0);
  EXPECT_DOUBLE_EQ(f0.stamp, 1.0);
  ASSERT_TRUE(f0.pose && f1.pose);
  EXPECT_EQ(f0.pose->t, cv::Vec3d(1, 2, 3));
  EXPECT_EQ(f1.pose->t, cv::Vec3d(4, 5, 6));
  EXPECT_NEAR(f1.pose->R(0, 1), -1.0, 1e-6);  // 90 degrees about z
  EXPECT_FALSE(f2.pose);                      // nearest is 0.1 s away: more than 0.02 s
  EXPECT_EQ(f0.depth.at<uint16_t>(0, 0), 5000);
  EXPECT_EQ(f1.depth.at<uint16_t>(0, 0), 5001);
  EXPECT_TRUE(f2.depth.empty());
  EXPECT_TRUE(same(f1.grey, cv::imread((dir / "rgb" / "1.png").string(), cv::IMREAD_GRAYSCALE)));
}

TEST(ImageSources, EurocMovesTheBodyGroundTruthToTheCamera) {
  const fs::path dir = fresh("euroc");
  const fs::path cam = dir / "mav0" / "cam0";
  fs::create_directories(cam / "data");
  cv::imwrite((cam / "data" / "1403636579763555584.png").string(), colour(64, 48, 0));
  write(cam / "data.csv",
        "#timestamp [ns],filename\n1403636579763555584,1403636579763555584.png\n");
  // The camera 10 cm to the body's +x, rotated 90 degrees about z.
  write(
      cam / "sensor.yaml",
      "%YAML:1.0\nsensor_type: camera\nT_BS:\n  cols: 4\n  rows: 4\n  data: [0.0, -1.0, 0.0, 0.1, "
      "1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]\nresolution: [752, 480]\n"
      "intrinsics: [458.654, 457.296, 367.215, 248.375]\n");
  write(dir / "mav0" / "state_groundtruth_estimate0" / "data.csv",
        "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
        "q_RS_z []\n1403636579763000000,1.0,2.0,3.0,1.0,0.0,0.0,0.0\n");
  auto source = vp::make_image_source(camera("euroc", dir), "/", 1);
  const vp::SourceFrame f = source->frame(0, 0);
  EXPECT_DOUBLE_EQ(f.stamp, 1403636579.763555584);
  ASSERT_TRUE(f.pose);
  EXPECT_LT(cv::norm(f.pose->t - cv::Vec3d(1.1, 2.0, 3.0)), 1e-12);  // body at (1,2,3), identity
  EXPECT_NEAR(f.pose->R(1, 0), 1.0, 1e-12);
  ASSERT_TRUE(source->intrinsics());
  EXPECT_DOUBLE_EQ(source->intrinsics()->fx, 458.654);
  EXPECT_EQ(source->intrinsics()->width, 752);
}

TEST(ImageSources, KittiReadsTimesPosesAndCalibration) {
  const fs::path root = fresh("kitti");
  const fs::path seq = kitti_sequence(root, ".png");
  write(seq / "times.txt", "0.000000e+00\n1.037359e-01\n");
  write(seq / "calib.txt", "P0: 718.856 0 607.1928 0 0 718.856 185.2157 0 0 0 1 0\n");
  write(root / "poses" / "05.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0.5 0 1 0 -0.1 0 0 1 2.25\n");
  auto source = vp::make_image_source(camera("kitti", seq), "/", 1);
  ASSERT_EQ(source->count(), 2u);
  const vp::SourceFrame f1 = source->frame(1, 0);
  EXPECT_DOUBLE_EQ(f1.stamp, 0.1037359);
  ASSERT_TRUE(f1.pose);
  EXPECT_EQ(f1.pose->t, cv::Vec3d(0.5, -0.1, 2.25));
  EXPECT_EQ(f1.grey.at<uint8_t>(0, 0), 10);
  ASSERT_TRUE(source->intrinsics());
  EXPECT_DOUBLE_EQ(source->intrinsics()->cy, 185.2157);
  EXPECT_EQ(source->intrinsics()->width, 64);
}

TEST(ImageSources, KittiTakesAPathEndingInASlashAndUpperCaseNames) {
  // "sequences/05/" must find ../../poses/05.txt (a trailing slash leaves the
  // folder's name empty), and 000000.PNG is taken as the folder source takes it.
  const fs::path root = fresh("kitti-slash");
  const fs::path seq = kitti_sequence(root, ".PNG");
  write(root / "poses" / "05.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0.5 0 1 0 -0.1 0 0 1 2.25\n");
  vp::CameraConfig c = camera("kitti", seq);
  c.source.path = seq.string() + "/";
  auto source = vp::make_image_source(c, "/", 1);
  ASSERT_EQ(source->count(), 2u);
  const vp::SourceFrame f1 = source->frame(1, 0);
  ASSERT_TRUE(f1.pose);
  EXPECT_EQ(f1.pose->t, cv::Vec3d(0.5, -0.1, 2.25));
  EXPECT_EQ(f1.grey.at<uint8_t>(0, 0), 10);
}

TEST(ImageSources, DataSetTimestampsKeepAllTheirDigits) {
  // A double holds ~16 digits: EuRoC's 1403636579762142976 ns printed from
  // one became ...762143135. The stamp is written as the data set gives it.
  const fs::path dir = fresh("euroc-stamps");
  const fs::path cam = dir / "mav0" / "cam0";
  fs::create_directories(cam / "data");
  cv::imwrite((cam / "data" / "a.png").string(), colour(64, 48, 0));
  write(cam / "data.csv", "#timestamp [ns],filename\n1403636579762142976,a.png\n");
  auto euroc = vp::make_image_source(camera("euroc", dir), "/", 1);
  EXPECT_EQ(euroc->frame(0, 0).stamp_text, "1403636579.762142976");
  const fs::path tum = fresh("tum-stamps");
  cv::imwrite((tum / "a.png").string(), colour(64, 48, 0));
  write(tum / "rgb.txt", "1305031102.175304 a.png\n");
  EXPECT_EQ(vp::make_image_source(camera("tum", tum), "/", 1)->frame(0, 0).stamp_text,
            "1305031102.175304");
}

TEST(ImageSources, IntrinsicsFollowTheResizeOrCropOfTheImages) {
  // 64 x 48 images with fx = fy = 50, principal point at the centre (31.5,
  // 23.5); calib.txt's P0 gives them.
  const fs::path seq = fresh("kitti-intrinsics");
  fs::create_directories(seq / "image_0");
  cv::imwrite((seq / "image_0" / "000000.png").string(), colour(64, 48, 1));
  write(seq / "calib.txt", "P0: 50 0 31.5 0 0 50 23.5 0 0 0 1 0\n");
  // Resized to 32 x 16: x' = (x + 0.5) * 32/64 - 0.5, y' = (y + 0.5) * 16/48 - 0.5.
  vp::CameraConfig resize = camera("kitti", seq, 32, 16);
  resize.source.size_policy = "resize";
  const auto r = vp::make_image_source(resize, "/", 1)->intrinsics();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->width, 32);
  EXPECT_EQ(r->height, 16);
  EXPECT_DOUBLE_EQ(r->fx, 25.0);
  EXPECT_DOUBLE_EQ(r->fy, 50.0 / 3.0);
  EXPECT_DOUBLE_EQ(r->cx, 15.5);
  EXPECT_DOUBLE_EQ(r->cy, 7.5);
  // A pixel centre mapped both ways lands on the same ray.
  const cv::Vec3d ray_source((40 - 31.5) / 50, (10 - 23.5) / 50, 1);
  const cv::Vec3d ray_camera = r->ray((40 + 0.5) * 0.5 - 0.5, (10 + 0.5) / 3 - 0.5);
  EXPECT_LT(cv::norm(ray_source - ray_camera), 1e-12);
  // Cropped to 40 x 30 about the centre: from (12, 9); focal lengths kept.
  vp::CameraConfig crop = camera("kitti", seq, 40, 30);
  crop.source.size_policy = "crop";
  const auto k = vp::make_image_source(crop, "/", 1)->intrinsics();
  ASSERT_TRUE(k);
  EXPECT_EQ(k->width, 40);
  EXPECT_DOUBLE_EQ(k->fx, 50.0);
  EXPECT_DOUBLE_EQ(k->cx, 19.5);
  EXPECT_DOUBLE_EQ(k->cy, 14.5);
  // What the camera streams agrees: the crop's pixel (0, 0) is the image's (12, 9).
  const cv::Mat image = cv::imread((seq / "image_0" / "000000.png").string(), cv::IMREAD_GRAYSCALE);
  EXPECT_EQ(vp::make_image_source(crop, "/", 1)->frame(0, 0).grey.at<uint8_t>(0, 0),
            image.at<uint8_t>(9, 12));
}

TEST(ImageSources, BadDataSetsAreErrorsNamingTheFile) {
  const fs::path dir = fresh("bad");
  write(dir / "rgb.txt", "1.0 rgb/missing.png\nabc rgb/x.png\n");
  EXPECT_EQ(error_of([&] { vp::make_image_source(camera("tum", dir), "/", 1); }),
            (dir / "rgb.txt").string() + ":2: field 1 'abc' is not a number");
  write(dir / "rgb.txt", "1.0 rgb/missing.png\n");
  auto source = vp::make_image_source(camera("tum", dir), "/", 1);
  EXPECT_EQ(error_of([&] { source->frame(0, 0); }),
            (dir / "rgb" / "missing.png").string() + ": image file not found");
  write(dir / "rgb" / "broken.png", "not a png at all");
  write(dir / "rgb.txt", "1.0 rgb/broken.png\n");
  EXPECT_EQ(error_of([&] { vp::make_image_source(camera("tum", dir), "/", 1)->frame(0, 0); }),
            (dir / "rgb" / "broken.png").string() + ": not a readable image");
  EXPECT_EQ(error_of([&] { vp::make_image_source(camera("folder", dir / "nowhere"), "/", 1); }),
            (dir / "nowhere").string() + ": not a folder");
  EXPECT_EQ(error_of([&] { vp::make_image_source(camera("euroc", dir), "/", 1); }),
            (dir / "mav0" / "cam0" / "data.csv").string() + ": cannot open");
}

TEST(ImageSources, TheSharedSampleImagesLoadAsAFolder) {
  const fs::path images = test::shared_images();
  SLAMVP_NEEDS_DIRECTORY(images);
  vp::CameraConfig c = camera("folder", images, 640, 480);
  c.source.size_policy = "resize";
  auto source = vp::make_image_source(c, "/", 1);
  ASSERT_GT(*source->count(), 0u);
  for (uint64_t n = 0; n < *source->count(); ++n) {
    const vp::SourceFrame f = source->frame(n, 0);
    EXPECT_EQ(f.grey.size(), cv::Size(640, 480)) << f.origin;
    EXPECT_EQ(f.grey.type(), CV_8UC1) << f.origin;
  }
}
