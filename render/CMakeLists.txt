# capsim_render: the headless OSMesa renderer behind `capsim render`
# (docs/rendering.md). It reads run files through src/io only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # Debian: libosmesa6-dev
find_package(PNG REQUIRED)                                 # libpng-dev
find_package(Freetype REQUIRED)                            # libfreetype-dev

set(CAPSIM_RENDER_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
    CACHE FILEPATH "Default font of capsim render (Debian: fonts-dejavu-core)")

file(GLOB CAPSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(capsim_render STATIC ${CAPSIM_RENDER_SOURCES})
target_include_directories(capsim_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capsim_render PUBLIC ${CAPSIM_BELOW_RENDER} PNG::PNG
                      PRIVATE PkgConfig::OSMESA Freetype::Freetype)
target_compile_definitions(capsim_render PRIVATE CAPSIM_RENDER_FONT="${CAPSIM_RENDER_FONT}")
