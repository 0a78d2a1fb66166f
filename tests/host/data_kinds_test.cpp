// The data kinds: every alternative of kinelab::Data has its DataKind, name and
// data_kind_v; ImageSequence and AnalogSet hold what the digitizer and C3D readers need;
// every value carries Metadata, an ordered text map.
#include <gtest/gtest.h>

#include <kinelab/data.hpp>

#include "kinelab/host/pipeline_runner.hpp"

namespace {

using kinelab::DataKind;

TEST(DataKinds, EveryAlternativeHasItsKindAndName) {
  const std::vector<std::pair<kinelab::Data, std::string>> values{
      {std::make_shared<const kinelab::Points2D>(), "Points2D"},
      {std::make_shared<const kinelab::Points3D>(), "Points3D"},
      {std::make_shared<const kinelab::CameraSet>(), "CameraSet"},
      {std::make_shared<const kinelab::SeriesSet>(), "Series"},
      {std::make_shared<const kinelab::EventList>(), "Events"},
      {std::make_shared<const kinelab::ImageSequence>(), "ImageSequence"},
      {std::make_shared<const kinelab::AnalogSet>(), "Analog"}};
  ASSERT_EQ(values.size(), std::variant_size_v<kinelab::Data>);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const DataKind k = kinelab::kind_of(values[i].first);
    EXPECT_EQ(static_cast<std::size_t>(k), i + 1) << values[i].second;  // append-only numbering
    EXPECT_EQ(kinelab::to_string(k), values[i].second);
  }
  EXPECT_EQ(kinelab::data_kind_v<kinelab::ImageSequence>, DataKind::image_sequence);
  EXPECT_EQ(kinelab::data_kind_v<kinelab::AnalogSet>, DataKind::analog);
  EXPECT_EQ(kinelab::to_string(DataKind::invalid), "invalid");
}

TEST(DataKinds, MetadataKeepsOrderReplacesInPlaceAndErases) {
  kinelab::Metadata m;
  EXPECT_TRUE(m.empty());
  m.set(kinelab::meta_keys::source_file, "trial1.csv");
  m.set("subject", "S03");
  m.set("units", "mm");
  m.set("subject", "S04");  // replaces, keeps its place
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m.entries()[0], (kinelab::Metadata::Entry{"source_file", "trial1.csv"}));
  EXPECT_EQ(m.entries()[1], (kinelab::Metadata::Entry{"subject", "S04"}));
  EXPECT_TRUE(m.has("units"));
  EXPECT_FALSE(m.has("trial"));
  EXPECT_EQ(m.get("subject"), "S04");
  EXPECT_EQ(m.get("trial", "unknown"), "unknown");
  EXPECT_EQ(m.find("trial"), nullptr);
  EXPECT_TRUE(m.erase("subject"));
  EXPECT_FALSE(m.erase("subject"));
  EXPECT_EQ(m.entries()[1].first, "units");
}

TEST(DataKinds, EveryValueCarriesMetadata) {
  kinelab::Points2D p2;
  kinelab::Points3D p3;
  kinelab::CameraSet c;
  kinelab::SeriesSet s;
  kinelab::EventList e;
  kinelab::ImageSequence i;
  kinelab::AnalogSet a;
  for (kinelab::Metadata* m : {&p2.meta, &p3.meta, &c.meta, &s.meta, &e.meta, &i.meta, &a.meta}) {
    m->set("subject", "S01");
    EXPECT_EQ(m->get("subject"), "S01");
  }
}

TEST(DataKinds, ImageSequenceTimesAndSource) {
  kinelab::ImageSequence v;
  v.camera = "cam1";
  v.video_file = "cam1.mp4";
  v.frame_count = 250;
  v.fps = 50.0;
  v.t0_s = 0.5;
  v.width_px = 1920;
  v.height_px = 1080;
  EXPECT_TRUE(v.is_video());
  EXPECT_EQ(v.frames(), 250);
  EXPECT_DOUBLE_EQ(v.time_s(25), 1.0);
  kinelab::ImageSequence files;
  files.frame_files = {"f0001.png", "f0002.png"};
  files.frame_count = 2;
  EXPECT_FALSE(files.is_video());
}

TEST(DataKinds, AnalogSetChannelsAndForcePlates) {
  kinelab::AnalogSet a;
  a.rate_hz = 1000.0;
  a.t0_s = -0.1;
  a.channels = {{"Fx1", "N", ""}, {"Fy1", "N", ""}, {"Fz1", "N", ""},
                {"Mx1", "N.m", ""}, {"My1", "N.m", ""}, {"Mz1", "N.m", ""}, {"EMG1", "V", "rectus femoris"}};
  a.values.setZero(2000, 7);
  kinelab::ForcePlate plate;
  plate.type = 2;
  plate.corners_m = {Eigen::Vector3d(0.6, 0.4, 0), Eigen::Vector3d(0, 0.4, 0), Eigen::Vector3d(0, 0, 0),
                     Eigen::Vector3d(0.6, 0, 0)};
  plate.channels = {0, 1, 2, 3, 4, 5};
  a.force_plates.push_back(plate);
  EXPECT_EQ(a.samples(), 2000);
  EXPECT_EQ(a.channel_count(), 7);
  EXPECT_EQ(a.index("EMG1"), 6);
  EXPECT_FALSE(a.index("EMG2").has_value());
  EXPECT_DOUBLE_EQ(a.time_s(100), 0.0);
  EXPECT_EQ(a.force_plates[0].origin_m, Eigen::Vector3d::Zero());
}

TEST(DataKinds, RunJsonSummariesCoverTheNewKinds) {
  auto video = std::make_shared<kinelab::ImageSequence>();
  video->camera = "cam1";
  video->video_file = "cam1.mp4";
  video->frame_count = 250;
  video->fps = 50.0;
  video->width_px = 1920;
  video->height_px = 1080;
  EXPECT_EQ(kinelab::host::summarize(kinelab::Data(std::shared_ptr<const kinelab::ImageSequence>(video))),
            "ImageSequence 'cam1': 250 frames at 50 Hz, 1920x1080 px, video");
  auto analog = std::make_shared<kinelab::AnalogSet>();
  analog->rate_hz = 1000.0;
  analog->channels = {{"Fz1", "N", ""}, {"EMG1", "V", ""}};
  analog->values.setZero(3000, 2);
  analog->force_plates.resize(1);
  EXPECT_EQ(kinelab::host::summarize(kinelab::Data(std::shared_ptr<const kinelab::AnalogSet>(analog))),
            "Analog: 2 channels x 3000 samples at 1000 Hz, 1 force plate");
  // Rates print as the shortest exact text, not with 6 digits or float noise.
  auto points = std::make_shared<kinelab::Points3D>();
  points->fps = 60000.0 / 1001.0;
  EXPECT_EQ(kinelab::host::summarize(kinelab::Data(std::shared_ptr<const kinelab::Points3D>(points))),
            "Points3D: 0 frames x 0 landmarks at 59.94005994005994 Hz");
}

}  // namespace
