#pragma once
// Transfer-function files: ParaView's JSON colour-map preset format
// ([{"Name", "ColorSpace", "RGBPoints": [x,r,g,b,...], "Points": [x,a,mid,sharp,...]}]),
// read and written, so TFs move between tfstudio and ParaView. 2D TFs use the documented
// "tfstudio" extension key of the same object (see docs/formats.md).
#include <filesystem>
#include <string>

#include "tfs/tf/transfer_function.h"

namespace tfs {

/// Reads a TF file. Throws InputError naming the file when it is missing, not valid JSON, not a
/// preset, or fails validate(). Only the first preset of an array is read; a missing "Points"
/// means opacity 1 everywhere; "Points" is read as (x, a, mid, sharp) quadruples when its length
/// is a multiple of 4, else as (x, a) pairs (details in docs/formats.md).
TransferFunction loadTransferFunction(const std::filesystem::path& path);
/// Parses preset JSON text; `what` names the source in error messages. Throws InputError.
TransferFunction parseTransferFunction(const std::string& json, const std::string& what);
/// Serialises as a one-element preset array (pretty-printed). Does not validate: a NaN is written
/// as null, which parseTransferFunction rejects. Doubles round-trip exactly; colours are written
/// as the shortest decimal that reads back as the same float.
std::string serializeTransferFunction(const TransferFunction& tf);
/// Writes atomically. Throws InputError naming the path when the TF fails validate() (nothing is
/// written) or the path is not writable.
void saveTransferFunction(const std::filesystem::path& path, const TransferFunction& tf);

}  // namespace tfs
