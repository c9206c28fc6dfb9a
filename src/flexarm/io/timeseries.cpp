#include "flexarm/io/timeseries.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/io/number_format.hpp"

namespace flexarm::io {

namespace {
constexpr std::size_t kRowsPerBlock = 128;
// The first block is handed over sooner, so that the writer's thread starts early: it is the
// slower of the two per row, and what it has not done when the simulation ends is waited for.
constexpr std::size_t kRowsInFirstBlock = 16;
}  // namespace

// Formats blocks of rows on its own thread and writes them to the stream in the order given.
// Blocks travel between the threads by move; emptied ones come back to be refilled, so that a
// run allocates only its first few blocks. Every buffer is reserved here, on the caller's thread,
// so that the writer's thread allocates and frees nothing: glibc would otherwise set up a malloc
// arena of its own for it, whose first pages cost a page fault each (docs/performance.md).
class BackgroundWriter {
 public:
  // `complete` fills in a row's derived columns (and gathers its figures) before it is formatted.
  BackgroundWriter(std::ostream& out, std::size_t columns, std::function<void(double*)> complete)
      : out_(out), columns_(columns), complete_(std::move(complete)) {
    queue_.reserve(kBlocksInFlight);
    taken_.reserve(kBlocksInFlight);
    spare_.reserve(kBlocksInFlight);
    // Shortest round-trip doubles take at most kShortestDoubleChars, and the comma.
    text_.reserve(kRowsPerBlock * columns_ * (kShortestDoubleChars + 1));
    thread_ = std::thread([this] { work(); });
  }
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;
  ~BackgroundWriter() { stop(); }

  // Queues a block for writing and hands back an empty one (with its capacity) to refill.
  std::vector<double> submit(std::vector<double>&& block) {
    std::vector<double> empty;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(std::move(block));
      if (!spare_.empty()) {
        empty = std::move(spare_.back());
        spare_.pop_back();
      }
    }
    wake_.notify_one();
    return empty;
  }

  // Writes everything queued and ends the thread.
  void stop() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_one();
    if (thread_.joinable()) {
      thread_.join();
    }
  }

 private:
  // Blocks queued or spare at once before a vector of them grows (on a slow stream, say).
  static constexpr std::size_t kBlocksInFlight = 64;

  void work() {
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
        if (queue_.empty()) {
          return;  // stopping, and all written
        }
        taken_.swap(queue_);  // all that is queued, in order; the queue is left empty
      }
      for (std::vector<double>& block : taken_) {
        for (std::size_t start = 0; start + columns_ <= block.size(); start += columns_) {
          complete_(&block[start]);
        }
        format(block);
        out_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
        block.clear();
      }
      const std::lock_guard<std::mutex> lock(mutex_);
      for (std::vector<double>& block : taken_) {
        spare_.push_back(std::move(block));
      }
      taken_.clear();
    }
  }

  void format(const std::vector<double>& block) {
    text_.clear();
    for (std::size_t start = 0; start + columns_ <= block.size(); start += columns_) {
      append(block[start]);
      for (std::size_t k = 1; k < columns_; ++k) {
        text_.push_back(',');
        append(block[start + k]);
      }
      text_.push_back('\n');
    }
  }

  void append(double value) {
    char buffer[kShortestDoubleChars];
    text_.append(buffer, formatShortest(value, buffer));
  }

  std::ostream& out_;
  std::size_t columns_;
  std::function<void(double*)> complete_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::vector<double>> queue_;  // blocks to write, oldest first
  std::vector<std::vector<double>> taken_;  // the writer's: the blocks it is writing now
  std::vector<std::vector<double>> spare_;  // emptied blocks, their capacity kept
  std::string text_;                        // the writer's: one block as text
  bool stopping_ = false;
  std::thread thread_;
};

TimeseriesRecorder::TimeseriesRecorder(const Model& model, JointController& controller,
                                       std::ostream* out, TipReference tip_reference)
    : model_(model),
      controller_(controller),
      out_(out),
      tip_reference_(std::move(tip_reference)),
      workspace_(model) {
  const int links = model.linkCount();
  q_ = Eigen::VectorXd::Zero(model.coordinateCount());
  deflections_ = Eigen::VectorXd::Zero(links);
  reference_angles_ = Eigen::VectorXd::Zero(links);
  reference_rates_ = Eigen::VectorXd::Zero(links);
  figures_.max_abs_tip_deflection = Eigen::VectorXd::Zero(links);
  figures_.max_abs_torque = Eigen::VectorXd::Zero(links);
  figures_.final_theta = Eigen::VectorXd::Zero(links);
  // The header, and where each group of columns starts (layout_), in one pass.
  std::string header;
  std::size_t count = 0;
  const auto add = [&](const std::string& name) {
    header += (count == 0 ? "" : ",") + name;
    return count++;
  };
  const auto perLink = [&](const char* name) {
    const std::size_t first = count;
    for (int i = 1; i <= links; ++i) {
      add(name + std::to_string(i));
    }
    return first;
  };
  add("t");
  layout_.theta = perLink("theta_");
  layout_.rate = perLink("dtheta_");
  layout_.deflection = perLink("tip_deflection_");
  layout_.tip = add("x");
  add("y");
  layout_.torque = perLink("torque_");
  if (tip_reference_) {
    layout_.desired = add("x_ref");
    add("y_ref");
    layout_.reference = perLink("theta_ref_");
  }
  // The modal coordinates, so that the deformed arm can be drawn from the file alone.
  layout_.modal = count;
  for (int i = 0; i < links; ++i) {
    for (int j = 1; j <= model.link(i).modes; ++j) {
      add("d_" + std::to_string(i + 1) + "_" + std::to_string(j));
    }
  }
  columns_ = count;
  if (out_ != nullptr) {
    *out_ << header << '\n';
    block_.reserve(kRowsPerBlock * columns_);
  }
}

TimeseriesRecorder::~TimeseriesRecorder() = default;

void TimeseriesRecorder::startWriter() {
  writer_ = std::make_unique<BackgroundWriter>(*out_, columns_,
                                               [this](double* row) { completeRow(row); });
}

void TimeseriesRecorder::finish() {
  if (!block_.empty()) {
    if (!writer_) {
      startWriter();
    }
    block_ = writer_->submit(std::move(block_));
  }
  writer_.reset();  // writes what is queued and joins the thread
  block_.clear();
}

// record() fills in the state columns of a row; this, the rest (layout_ says where each is).
void TimeseriesRecorder::completeRow(double* row) {
  const auto links = static_cast<std::size_t>(model_.linkCount());
  const std::vector<int>& joints = model_.jointIndices();
  // q again from the row, which holds every coordinate: the hub angles and the modal ones.
  for (std::size_t i = 0; i < links; ++i) {
    q_(joints[i]) = row[layout_.theta + i];
  }
  std::size_t column = layout_.modal;
  for (const LinkModel& link : model_.links()) {
    for (int j = 1; j <= link.modes; ++j) {
      q_(link.coordinate_offset + j) = row[column++];
    }
  }
  tipDeflections(model_, q_, deflections_);
  const Eigen::Vector2d tip = tipPosition(model_, workspace_, q_);
  for (std::size_t i = 0; i < links; ++i) {
    row[layout_.deflection + i] = deflections_(static_cast<Eigen::Index>(i));
  }
  row[layout_.tip] = tip.x();
  row[layout_.tip + 1] = tip.y();
  Eigen::Vector2d desired = tip;
  if (tip_reference_) {
    desired = tip_reference_(row[0]);
    row[layout_.desired] = desired.x();
    row[layout_.desired + 1] = desired.y();
  }
  gather(row, tip, desired);
}

void TimeseriesRecorder::gather(const double* row, const Eigen::Vector2d& tip,
                                const Eigen::Vector2d& desired) {
  const auto links = static_cast<std::size_t>(model_.linkCount());
  figures_.max_abs_tip_deflection =
      figures_.max_abs_tip_deflection.cwiseMax(deflections_.cwiseAbs());
  for (std::size_t i = 0; i < links; ++i) {
    const auto link = static_cast<Eigen::Index>(i);
    figures_.max_abs_torque(link) =
        std::max(figures_.max_abs_torque(link), std::abs(row[layout_.torque + i]));
    figures_.final_theta(link) = row[layout_.theta + i];
  }
  figures_.final_tip = tip;
  if (observer) {
    observer(row[0], tip, deflections_, desired);
  }
}

void TimeseriesRecorder::record(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                const Eigen::VectorXd& torques) {
  const auto links = static_cast<std::size_t>(model_.linkCount());
  const std::vector<int>& joints = model_.jointIndices();
  const std::size_t start = block_.size();
  block_.resize(start + columns_);
  double* row = &block_[start];
  row[0] = t;
  for (std::size_t i = 0; i < links; ++i) {
    const auto link = static_cast<Eigen::Index>(i);
    row[layout_.theta + i] = q(joints[i]);
    row[layout_.rate + i] = v(joints[i]);
    row[layout_.torque + i] = torques(link);
  }
  if (tip_reference_) {
    // The command holds caches of its own: it is asked here, on the simulation's thread.
    controller_.reference(t, reference_angles_, reference_rates_);
    for (std::size_t i = 0; i < links; ++i) {
      row[layout_.reference + i] = reference_angles_(static_cast<Eigen::Index>(i));
    }
  }
  std::size_t column = layout_.modal;
  for (const LinkModel& link : model_.links()) {
    for (int j = 1; j <= link.modes; ++j) {
      row[column++] = q(link.coordinate_offset + j);
    }
  }
  if (out_ == nullptr) {
    completeRow(row);  // nothing to write: the figures only, the row reused
    block_.clear();
    return;
  }
  if (block_.size() >= (writer_ ? kRowsPerBlock : kRowsInFirstBlock) * columns_) {
    if (!writer_) {
      startWriter();
    }
    block_ = writer_->submit(std::move(block_));
    block_.reserve(kRowsPerBlock * columns_);
  }
}

}  // namespace flexarm::io
