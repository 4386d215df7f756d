// A frame's columns as one row of doubles (frame_row_writer.h).
#include "gaitscope/solver/frame_row_writer.h"

#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

#include "gaitscope/params/units.h"

namespace gaitscope::solver {

FrameRowWriter::FrameRowWriter(std::span<const FrameColumn* const> columns, Values values)
    : width_(columns.size()), values_(values) {
  for (const FrameColumn* column : columns) {
    const ColumnStorage& storage = column->storage;
    if (storage.type == ColumnStorage::Type::None)
      throw std::invalid_argument("FrameRowWriter: column " + column->name +
                                  " has no storage in FrameData");
    const bool plainDouble = storage.type == ColumnStorage::Type::Double && !column->angle;
    if (plainDouble && !copies_.empty()) {
      Copy& last = copies_.back();
      if (last.type == ColumnStorage::Type::Double && !last.angle &&
          last.offset + last.count * sizeof(double) == storage.offset) {
        ++last.count; // the next double in memory: one block
        continue;
      }
    }
    copies_.push_back({storage.type, column->angle, storage.offset, 1});
  }
}

void FrameRowWriter::write(const FrameData& frame, double* row) const {
  const auto* base = reinterpret_cast<const unsigned char*>(&frame);
  constexpr double kFieldDegreesPerRadian = 180.0 / std::numbers::pi; // as fieldValue()
  for (const Copy& copy : copies_) {
    const unsigned char* at = base + copy.offset;
    switch (copy.type) {
    case ColumnStorage::Type::Double:
      if (copy.angle) {
        double radians;
        std::memcpy(&radians, at, sizeof radians);
        *row++ =
            values_ == Values::Csv ? params::degrees(radians) : radians * kFieldDegreesPerRadian;
      } else {
        std::memcpy(row, at, copy.count * sizeof(double));
        row += copy.count;
      }
      break;
    case ColumnStorage::Type::Int: {
      int value;
      std::memcpy(&value, at, sizeof value);
      *row++ = value;
      break;
    }
    case ColumnStorage::Type::Bool: {
      bool value;
      std::memcpy(&value, at, sizeof value);
      *row++ = value ? 1.0 : 0.0;
      break;
    }
    case ColumnStorage::Type::Branch: {
      IkBranch value;
      std::memcpy(&value, at, sizeof value);
      *row++ = value == IkBranch::Singular ? 1.0 : 0.0;
      break;
    }
    case ColumnStorage::Type::None:
      break; // refused by the constructor
    }
  }
}

} // namespace gaitscope::solver
