// The runtime's only exported function: the loader/runtime interface negotiation of the
// OpenXR loader specification ("Loader/Runtime Interface Negotiation"). Debian's SDK does
// not ship loader_interfaces.h, so the structures are declared here as that specification
// (and the registry, xr.xml) define them.

#include <openxr/openxr.h>

#include "entry_points.h"

extern "C" {

enum XrLoaderInterfaceStructs {
  XR_LOADER_INTERFACE_STRUCT_UNINTIALIZED = 0,
  XR_LOADER_INTERFACE_STRUCT_LOADER_INFO,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_REQUEST,
  XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_CREATE_INFO,
  XR_LOADER_INTERFACE_STRUCT_API_LAYER_NEXT_INFO,
};

#define XR_LOADER_INFO_STRUCT_VERSION 1
#define XR_RUNTIME_INFO_STRUCT_VERSION 1
#define XR_CURRENT_LOADER_RUNTIME_VERSION 1

struct XrNegotiateLoaderInfo {
  XrLoaderInterfaceStructs structType;  // XR_LOADER_INTERFACE_STRUCT_LOADER_INFO
  uint32_t structVersion;               // XR_LOADER_INFO_STRUCT_VERSION
  size_t structSize;                    // sizeof(XrNegotiateLoaderInfo)
  uint32_t minInterfaceVersion;
  uint32_t maxInterfaceVersion;
  XrVersion minApiVersion;
  XrVersion maxApiVersion;
};

struct XrNegotiateRuntimeRequest {
  XrLoaderInterfaceStructs structType;            // XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST
  uint32_t structVersion;                         // XR_RUNTIME_INFO_STRUCT_VERSION
  size_t structSize;                              // sizeof(XrNegotiateRuntimeRequest)
  uint32_t runtimeInterfaceVersion;               // written by the runtime
  XrVersion runtimeApiVersion;                    // written by the runtime
  PFN_xrGetInstanceProcAddr getInstanceProcAddr;  // written by the runtime
};

__attribute__((visibility("default"))) XrResult xrNegotiateLoaderRuntimeInterface(
    const XrNegotiateLoaderInfo* loader_info, XrNegotiateRuntimeRequest* runtime_request) {
  if (loader_info == nullptr || runtime_request == nullptr ||
      loader_info->structType != XR_LOADER_INTERFACE_STRUCT_LOADER_INFO ||
      loader_info->structVersion != XR_LOADER_INFO_STRUCT_VERSION ||
      loader_info->structSize != sizeof(XrNegotiateLoaderInfo) ||
      runtime_request->structType != XR_LOADER_INTERFACE_STRUCT_RUNTIME_REQUEST ||
      runtime_request->structVersion != XR_RUNTIME_INFO_STRUCT_VERSION ||
      runtime_request->structSize != sizeof(XrNegotiateRuntimeRequest))
    return XR_ERROR_INITIALIZATION_FAILED;
  // Interface version 1, OpenXR 1.0.
  if (loader_info->minInterfaceVersion > XR_CURRENT_LOADER_RUNTIME_VERSION ||
      loader_info->maxInterfaceVersion < XR_CURRENT_LOADER_RUNTIME_VERSION ||
      loader_info->minApiVersion > XR_MAKE_VERSION(1, 0, 0xfff) ||
      loader_info->maxApiVersion < XR_MAKE_VERSION(1, 0, 0))
    return XR_ERROR_INITIALIZATION_FAILED;
  runtime_request->runtimeInterfaceVersion = XR_CURRENT_LOADER_RUNTIME_VERSION;
  runtime_request->runtimeApiVersion = XR_CURRENT_API_VERSION;
  runtime_request->getInstanceProcAddr = &egoreach::simxr::api::xrGetInstanceProcAddr;
  return XR_SUCCESS;
}

}  // extern "C"
