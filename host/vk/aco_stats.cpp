#include "vk/aco_stats.hpp"

#include "vk/glslang_spirv.hpp"
#include "vk/spirv_interface.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#if __has_include(<vulkan/vulkan.h>)
#define VK_NO_PROTOTYPES  // every entry point from the loader the child opens
#include <vulkan/vulkan.h>
#define SREFL_HAS_VULKAN_HEADERS 1
#include "vk/pipeline_state.hpp"
#endif

namespace srefl::vk {
namespace fs = std::filesystem;
namespace {

// RADV's loader manifest: SREFL_RADV_ICD where set (a test points it at a missing file), else the
// first radeon_icd.*.json of the loader's standard folders.
std::string radv_icd() {
    if (const char* icd = std::getenv("SREFL_RADV_ICD")) return icd;
    for (const char* dir : {"/usr/share/vulkan/icd.d", "/usr/local/share/vulkan/icd.d", "/etc/vulkan/icd.d"}) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (e.path().filename().string().rfind("radeon_icd", 0) == 0) return e.path().string();
    }
    return "";
}

constexpr const char* kLoader = "libvulkan.so.1";

// The statistics the bench reads, by RADV's names (radv_pipeline.c, radv_GetPipelineExecutableStatisticsKHR).
struct Field {
    const char* name;
    int AcoStats::*member;
};
const Field kFields[] = {
    {"Instructions", &AcoStats::instructions},     {"SGPRs", &AcoStats::sgprs},
    {"VGPRs", &AcoStats::vgprs},                   {"Spilled SGPRs", &AcoStats::spilled_sgprs},
    {"Spilled VGPRs", &AcoStats::spilled_vgprs},   {"Code size", &AcoStats::code_size},
    {"Subgroups per SIMD", &AcoStats::subgroups_per_simd}, {"Latency", &AcoStats::latency},
    {"Inverse Throughput", &AcoStats::inverse_throughput},
    {"subgroup size", &AcoStats::subgroup_size},  // the executable's property, not a statistic: sent as one
};

#ifdef SREFL_HAS_VULKAN_HEADERS

// Thrown in the child; its text goes back through the pipe.
struct ChildError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

void check(VkResult r, const char* call) {
    if (r != VK_SUCCESS) throw ChildError(std::string(call) + " failed (VkResult " + std::to_string(int(r)) + ")");
}
#define SREFL_VK(call) check(call, #call)

VkDescriptorType descriptor_type(DescriptorKind k) {
    switch (k) {
        case DescriptorKind::uniform_buffer: return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        case DescriptorKind::storage_buffer: return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        case DescriptorKind::combined_image_sampler: return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        case DescriptorKind::sampled_image: return VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
        case DescriptorKind::storage_image: return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
        case DescriptorKind::sampler: return VK_DESCRIPTOR_TYPE_SAMPLER;
    }
    return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
}

VkFormat float_format(int components) {
    switch (components) {
        case 1: return VK_FORMAT_R32_SFLOAT;
        case 2: return VK_FORMAT_R32G32_SFLOAT;
        default: return VK_FORMAT_R32G32B32A32_SFLOAT;  // vec3 too: there is no 96-bit colour attachment
    }
}

// The child's Vulkan: the null device and the entry points a compile needs. Nothing is destroyed:
// the child exits right after its compiles, and the process's end frees it all.
struct Device {
    VkDevice device = VK_NULL_HANDLE;
    std::string name;
    PFN_vkCreateShaderModule vkCreateShaderModule = nullptr;
    PFN_vkCreateDescriptorSetLayout vkCreateDescriptorSetLayout = nullptr;
    PFN_vkCreatePipelineLayout vkCreatePipelineLayout = nullptr;
    PFN_vkCreateGraphicsPipelines vkCreateGraphicsPipelines = nullptr;
    PFN_vkGetPipelineExecutablePropertiesKHR vkGetPipelineExecutablePropertiesKHR = nullptr;
    PFN_vkGetPipelineExecutableStatisticsKHR vkGetPipelineExecutableStatisticsKHR = nullptr;
};

Device open_device() {
    void* loader = dlopen(kLoader, RTLD_NOW | RTLD_LOCAL);
    if (!loader) throw ChildError(std::string("RADV not available: no Vulkan loader (") + kLoader + "; Debian: libvulkan1)");
    auto gipa = reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(loader, "vkGetInstanceProcAddr"));
    if (!gipa) throw ChildError("RADV not available: the Vulkan loader has no vkGetInstanceProcAddr");
#define SREFL_LOAD(instance, name) auto name = reinterpret_cast<PFN_##name>(gipa(instance, #name))
    SREFL_LOAD(VK_NULL_HANDLE, vkCreateInstance);

    VkApplicationInfo app{};
    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.pApplicationName = "srefl aco_stats";
    app.apiVersion = VK_API_VERSION_1_3;  // dynamic rendering: no render pass to make
    VkInstanceCreateInfo instance_info{};
    instance_info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    instance_info.pApplicationInfo = &app;
    VkInstance instance;
    if (VkResult r = vkCreateInstance(&instance_info, nullptr, &instance); r != VK_SUCCESS)
        throw ChildError("RADV not available: vkCreateInstance failed (VkResult " + std::to_string(int(r)) + ")");
    SREFL_LOAD(instance, vkEnumeratePhysicalDevices);
    SREFL_LOAD(instance, vkGetPhysicalDeviceProperties);
    SREFL_LOAD(instance, vkCreateDevice);
    SREFL_LOAD(instance, vkGetDeviceProcAddr);
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance, &count, nullptr);
    if (count == 0) throw ChildError("RADV not available: no device (is the family name known to this Mesa?)");
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(instance, &count, devices.data());
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(devices[0], &props);
    Device d;
    d.name = props.deviceName;
    if (props.apiVersion < VK_API_VERSION_1_3)
        throw ChildError(std::string("RADV not available: ") + props.deviceName + " has no Vulkan 1.3");

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{};
    queue.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    VkPhysicalDevicePipelineExecutablePropertiesFeaturesKHR executable{};
    executable.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PIPELINE_EXECUTABLE_PROPERTIES_FEATURES_KHR;
    executable.pipelineExecutableInfo = VK_TRUE;
    VkPhysicalDeviceVulkan13Features v13{};
    v13.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
    v13.dynamicRendering = VK_TRUE;
    v13.pNext = &executable;
    const char* extension = VK_KHR_PIPELINE_EXECUTABLE_PROPERTIES_EXTENSION_NAME;
    VkDeviceCreateInfo device_info{};
    device_info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    device_info.pNext = &v13;
    device_info.queueCreateInfoCount = 1;
    device_info.pQueueCreateInfos = &queue;
    device_info.enabledExtensionCount = 1;
    device_info.ppEnabledExtensionNames = &extension;
    SREFL_VK(vkCreateDevice(devices[0], &device_info, nullptr, &d.device));
#define SREFL_LOAD_DEVICE(name) d.name = reinterpret_cast<PFN_##name>(vkGetDeviceProcAddr(d.device, #name))
    SREFL_LOAD_DEVICE(vkCreateShaderModule);
    SREFL_LOAD_DEVICE(vkCreateDescriptorSetLayout);
    SREFL_LOAD_DEVICE(vkCreatePipelineLayout);
    SREFL_LOAD_DEVICE(vkCreateGraphicsPipelines);
    SREFL_LOAD_DEVICE(vkGetPipelineExecutablePropertiesKHR);
    SREFL_LOAD_DEVICE(vkGetPipelineExecutableStatisticsKHR);
    return d;
}

// One pipeline of the two shaders on the device: its fragment executable's statistics as
// "name\tvalue" lines.
std::string pipeline_stats(const Device& d, const std::vector<uint32_t>& vertex, const std::vector<uint32_t>& fragment) {
    const VkDevice device = d.device;
    std::string out;

    auto module = [&](const std::vector<uint32_t>& spirv) {
        VkShaderModuleCreateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
        info.codeSize = spirv.size() * sizeof(uint32_t);
        info.pCode = spirv.data();
        VkShaderModule m;
        SREFL_VK(d.vkCreateShaderModule(device, &info, nullptr, &m));
        return m;
    };

    // One set layout per set number the shaders use (empty ones between), every binding visible
    // to both stages: the shaders' own declarations, so the layout fits any composed variant.
    std::map<uint32_t, std::vector<VkDescriptorSetLayoutBinding>> sets;
    const SpirvInterface vs = spirv_interface(vertex), fs_ = spirv_interface(fragment);
    std::vector<Descriptor> all = vs.descriptors;
    for (const Descriptor& d : fs_.descriptors)
        if (std::find(all.begin(), all.end(), d) == all.end()) all.push_back(d);
    for (const Descriptor& d : all)
        sets[d.set].push_back({d.binding, descriptor_type(d.kind), 1, VK_SHADER_STAGE_ALL_GRAPHICS, nullptr});
    std::vector<VkDescriptorSetLayout> layouts(sets.empty() ? 0 : sets.rbegin()->first + 1);
    for (uint32_t s = 0; s < layouts.size(); ++s) {
        VkDescriptorSetLayoutCreateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
        info.bindingCount = uint32_t(sets[s].size());
        info.pBindings = sets[s].data();
        SREFL_VK(d.vkCreateDescriptorSetLayout(device, &info, nullptr, &layouts[s]));
    }
    VkPipelineLayoutCreateInfo layout_info{};
    layout_info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layout_info.setLayoutCount = uint32_t(layouts.size());
    layout_info.pSetLayouts = layouts.data();
    VkPipelineLayout layout;
    SREFL_VK(d.vkCreatePipelineLayout(device, &layout_info, nullptr, &layout));

    // A float attachment of the output's width at each location the fragment shader writes.
    std::vector<VkFormat> formats;
    for (int c : fs_.output_components) formats.push_back(c == 0 ? VK_FORMAT_UNDEFINED : float_format(c));
    VkPipelineRenderingCreateInfo rendering{};
    rendering.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO;
    rendering.colorAttachmentCount = uint32_t(formats.size());
    rendering.pColorAttachmentFormats = formats.data();
    const VkShaderModule vertex_module = module(vertex), fragment_module = module(fragment);
    FullscreenPipeline state(vertex_module, fragment_module, {256, 256}, formats.size(), layout);
    state.info.pNext = &rendering;
    state.info.flags = VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR;
    VkPipeline pipeline;
    SREFL_VK(d.vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &state.info, nullptr, &pipeline));

    VkPipelineInfoKHR pipeline_info{};
    pipeline_info.sType = VK_STRUCTURE_TYPE_PIPELINE_INFO_KHR;
    pipeline_info.pipeline = pipeline;
    uint32_t executables = 0;
    SREFL_VK(d.vkGetPipelineExecutablePropertiesKHR(device, &pipeline_info, &executables, nullptr));
    std::vector<VkPipelineExecutablePropertiesKHR> properties(executables);
    for (auto& p : properties) p.sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_PROPERTIES_KHR;
    SREFL_VK(d.vkGetPipelineExecutablePropertiesKHR(device, &pipeline_info, &executables, properties.data()));
    for (uint32_t e = 0; e < executables; ++e) {
        if (!(properties[e].stages & VK_SHADER_STAGE_FRAGMENT_BIT)) continue;
        out += "subgroup size\t" + std::to_string(properties[e].subgroupSize) + "\n";
        VkPipelineExecutableInfoKHR which{};
        which.sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INFO_KHR;
        which.pipeline = pipeline;
        which.executableIndex = e;
        uint32_t n = 0;
        SREFL_VK(d.vkGetPipelineExecutableStatisticsKHR(device, &which, &n, nullptr));
        std::vector<VkPipelineExecutableStatisticKHR> stats(n);
        for (auto& s : stats) s.sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_STATISTIC_KHR;
        SREFL_VK(d.vkGetPipelineExecutableStatisticsKHR(device, &which, &n, stats.data()));
        for (const auto& s : stats) {
            long long v = 0;
            switch (s.format) {
                case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_BOOL32_KHR: v = s.value.b32; break;
                case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_INT64_KHR: v = s.value.i64; break;
                case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_UINT64_KHR: v = (long long)s.value.u64; break;
                case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_FLOAT64_KHR: v = (long long)s.value.f64; break;
                default: break;
            }
            out += std::string(s.name) + "\t" + std::to_string(v) + "\n";
        }
        return out;
    }
    throw ChildError("the pipeline has no fragment executable");
}

// A 0700 folder for XDG_RUNTIME_DIR where the caller's is unset or gone (Mesa warns and may fail
// without one); removed with its files on scope exit.
struct RuntimeDir {
    std::string made;
    RuntimeDir() {
        const char* d = std::getenv("XDG_RUNTIME_DIR");
        std::error_code ec;
        if (d && fs::is_directory(d, ec)) return;
        std::string pattern = (fs::temp_directory_path() / "srefl_radv_XXXXXX").string();
        if (mkdtemp(pattern.data())) made = pattern;  // mkdtemp makes it 0700
    }
    ~RuntimeDir() {
        std::error_code ec;
        if (!made.empty()) fs::remove_all(made, ec);
    }
};

#endif  // SREFL_HAS_VULKAN_HEADERS

}  // namespace

const std::vector<std::string>& aco_families() {
    static const std::vector<std::string> families{"navi21", "gfx1100", "vega10"};
    return families;
}

std::string radv_missing() {
#ifndef SREFL_HAS_VULKAN_HEADERS
    return "RADV not available: srefl was built without the Vulkan headers (libvulkan-dev)";
#else
    const std::string icd = radv_icd();
    std::error_code ec;
    if (icd.empty() || !fs::is_regular_file(icd, ec))
        return "RADV not available: no RADV driver manifest (" + (icd.empty() ? "radeon_icd.*.json" : icd) +
               "; Debian: mesa-vulkan-drivers)";
    // The loader itself is opened in the child only (its missing is the child's answer): loaded
    // here, it would be this process's, set up before the child picks its driver.
    return "";
#endif
}

namespace {

#ifdef SREFL_HAS_VULKAN_HEADERS
// Runs one family's compiles in a forked child: "shader\tI" opens shader I's lines, then
// "device\tNAME", the statistics or "error\tWHY". Returns the text and the child's wait status.
std::string run_family(const std::vector<std::pair<std::vector<uint32_t>, std::vector<uint32_t>>>& spirv,
                       const std::string& family, const std::string& icd, const RuntimeDir& runtime, int& status) {
    int fds[2];
    if (pipe(fds) != 0) return "error\tcannot make a pipe\n";
    const pid_t pid = fork();
    if (pid < 0) return close(fds[0]), close(fds[1]), "error\tcannot fork\n";
    if (pid == 0) {
        // The child: its environment picks RADV and the family before the loader is opened.
        close(fds[0]);
        setenv("VK_ICD_FILENAMES", icd.c_str(), 1);
        setenv("VK_DRIVER_FILES", icd.c_str(), 1);
        setenv("RADV_FORCE_FAMILY", family.c_str(), 1);
        setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);  // always ACO's compile, nothing written to ~/.cache
        unsetenv("VK_INSTANCE_LAYERS");
        if (!runtime.made.empty()) setenv("XDG_RUNTIME_DIR", runtime.made.c_str(), 1);
        // RADV warns on stderr that the null device is not conformant: not the caller's business.
        if (!std::getenv("SREFL_ACO_VERBOSE")) {
            const int null = open("/dev/null", O_WRONLY);
            if (null >= 0) dup2(null, 2);
        }
        auto send = [&](const std::string& text) {
            for (size_t done = 0; done < text.size();) {
                const ssize_t n = write(fds[1], text.data() + done, text.size() - done);
                if (n <= 0) return;
                done += size_t(n);
            }
        };
        int code = 0;
        try {
            const Device d = open_device();
            for (size_t i = 0; i < spirv.size(); ++i) {
                std::string text = "shader\t" + std::to_string(i) + "\ndevice\t" + d.name + "\n";
                try {
                    text += pipeline_stats(d, spirv[i].first, spirv[i].second);
                } catch (const std::exception& e) {
                    text += std::string("error\t") + e.what() + "\n", code = 1;
                }
                send(text);  // shader by shader: a crash later leaves these
            }
        } catch (const std::exception& e) {
            send(std::string("error\t") + e.what() + "\n"), code = 1;
        }
        _exit(code);  // not exit(): the parent's atexit handlers and static destructors are not the child's
    }
    close(fds[1]);
    std::string text;
    char buffer[4096];
    for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, size_t(n));
    close(fds[0]);
    waitpid(pid, &status, 0);
    return text;
}
#endif

}  // namespace

std::vector<std::vector<AcoStats>> aco_stats(const std::vector<AcoShaderText>& shaders,
                                             const std::vector<std::string>& families) {
    std::vector<std::vector<AcoStats>> result(shaders.size(), std::vector<AcoStats>(families.size()));
    auto fail_all = [&](const std::string& why, size_t f) {
        for (auto& row : result)
            if (row[f].why_not.empty() && row[f].device.empty()) row[f].why_not = why;
    };
    if (std::string why = radv_missing(); !why.empty()) {
        for (size_t f = 0; f < families.size(); ++f) fail_all(why, f);
        return result;
    }
#ifdef SREFL_HAS_VULKAN_HEADERS
    // SPIR-V once a shader, for every family; a shader glslang rejects is left out of the children.
    std::vector<std::pair<std::vector<uint32_t>, std::vector<uint32_t>>> spirv;
    std::vector<size_t> index;  // spirv[k] is shaders[index[k]]
    for (size_t i = 0; i < shaders.size(); ++i) {
        try {
            spirv.emplace_back(compile_spirv(shaders[i].vertex, "vert"), compile_spirv(shaders[i].fragment, "frag"));
            index.push_back(i);
        } catch (const std::exception& e) {
            for (AcoStats& s : result[i]) s.why_not = e.what();
        }
    }
    if (spirv.empty()) return result;
    const std::string icd = radv_icd();
    const RuntimeDir runtime;
    for (size_t f = 0; f < families.size(); ++f) {
        int status = 0;
        std::istringstream lines(run_family(spirv, families[f], icd, runtime, status));
        std::string line, first_error;
        AcoStats* current = nullptr;
        while (std::getline(lines, line)) {
            const size_t tab = line.find('\t');
            if (tab == std::string::npos) continue;
            const std::string name = line.substr(0, tab), value = line.substr(tab + 1);
            if (name == "shader") {
                const size_t k = size_t(std::atoi(value.c_str()));
                current = k < index.size() ? &result[index[k]][f] : nullptr;
            } else if (name == "error" && !current) {
                first_error = value;  // before any shader: the device could not be made
            } else if (current) {
                if (name == "error") current->why_not = value;
                else if (name == "device") current->device = value;
                else
                    for (const Field& field : kFields)
                        if (name == field.name) current->*field.member = std::atoi(value.c_str());
            }
        }
        if (first_error.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) <= 1))
            first_error = WIFSIGNALED(status) ? "the compile crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
                                              : "the compile failed (exit " + std::to_string(WEXITSTATUS(status)) + ")";
        fail_all(first_error.empty() ? "no statistics came back" : first_error, f);
        for (auto& row : result)
            if (row[f].ok() && row[f].device.find("RADV") == std::string::npos)
                row[f].why_not = "RADV not available: the device made is \"" + row[f].device + "\", not RADV's";
    }
#endif
    return result;
}

AcoStats aco_stats(const std::string& vertex_glsl, const std::string& fragment_glsl, const std::string& family) {
    return aco_stats({{vertex_glsl, fragment_glsl}}, {family}).at(0).at(0);
}

}  // namespace srefl::vk
