#pragma once
// Glue between VTK's readers and tfs::Volume: VTK reports failures by printing through its output
// window rather than by throwing, so every read runs under a capture that turns those messages
// into one InputError line and keeps them off the user's console.
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <mutex>
#include <string>
#include <vector>

#include "tfs/core/volume.h"

class vtkAlgorithm;
class vtkDataArray;
class vtkImageData;

namespace tfs::io_detail {

/// Collects VTK's messages instead of printing them.
class CaptureWindow : public vtkOutputWindow {
  public:
    static CaptureWindow* New();
    vtkTypeMacro(CaptureWindow, vtkOutputWindow)

        void DisplayText(const char*) override {}
    void DisplayErrorText(const char* text) override;
    void DisplayWarningText(const char*) override {}
    void DisplayGenericWarningText(const char*) override {}
    void DisplayDebugText(const char*) override {}

    std::vector<std::string> errors;  ///< one line each, without VTK's file/line preamble
};

/// While alive, VTK messages go to a CaptureWindow and vtkLogger's stderr output is off. Both are
/// process-wide, so captures (and therefore VTK reads) are serialised by a mutex.
class VtkMessageCapture {
  public:
    VtkMessageCapture();
    ~VtkMessageCapture();
    VtkMessageCapture(const VtkMessageCapture&) = delete;
    VtkMessageCapture& operator=(const VtkMessageCapture&) = delete;

    [[nodiscard]] const std::vector<std::string>& errors() const { return window_->errors; }

  private:
    std::unique_lock<std::mutex> lock_;
    vtkSmartPointer<vtkOutputWindow> previous_;
    vtkSmartPointer<CaptureWindow> window_;
    int loggerLevel_;
};

/// Runs reader->Update() under a capture. Throws InputError naming `file` when VTK reported an
/// error or set an error code; `what` starts the message (e.g. "cannot read NIfTI data").
void updateReader(vtkAlgorithm* reader, const std::string& file, const std::string& what);

/// The scalar type of a VTK array as a tfs type. Throws InputError naming `file` for types that
/// tfs does not read (64-bit integers, strings ...).
ScalarType scalarTypeOf(vtkDataArray* array, const std::string& file);

/// Copies a one-component image into a Volume (dims, spacing, origin, data as float, x fastest).
/// flipY and flipZ reverse the rows and slices (VTK's DICOM reader stores both reversed).
/// Throws InputError naming `file` for vector data, a missing scalar array or an unsupported
/// scalar type.
Volume toVolume(vtkImageData* image, vtkDataArray* scalars, const std::string& file,
                bool flipY = false, bool flipZ = false);

}  // namespace tfs::io_detail
