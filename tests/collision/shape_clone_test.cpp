// Shape::Clone into a BlockAllocator, and destruction the way fixtures do it.
#include <gtest/gtest.h>

#include "tumble/block_allocator.h"
#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/edge_shape.h"
#include "tumble/polygon_shape.h"

namespace {

using tumble::BlockAllocator;
using tumble::Shape;
using tumble::Vec2;

template <typename T>
void Destroy(Shape* shape, BlockAllocator* allocator) {
    shape->~Shape();
    allocator->Free(shape, static_cast<int32_t>(sizeof(T)));
}

TEST(ShapeClone, EveryShapeClonesIntoTheAllocatorAsAnIndependentCopy) {
    BlockAllocator allocator;

    tumble::CircleShape circle;
    circle.m_radius = 0.7f;
    circle.m_p = Vec2(1, 2);
    Shape* c = circle.Clone(&allocator);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->GetType(), Shape::e_circle);
    EXPECT_EQ(static_cast<tumble::CircleShape*>(c)->m_p, Vec2(1, 2));
    EXPECT_FLOAT_EQ(c->m_radius, 0.7f);

    tumble::PolygonShape polygon;
    polygon.SetAsBox(1, 2);
    Shape* p = polygon.Clone(&allocator);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(static_cast<tumble::PolygonShape*>(p)->m_count, 4);
    EXPECT_EQ(static_cast<tumble::PolygonShape*>(p)->m_vertices[2], Vec2(1, 2));

    tumble::EdgeShape edge;
    edge.Set(Vec2(0, 0), Vec2(1, 1));
    edge.m_vertex3 = Vec2(2, 1);
    edge.m_hasVertex3 = true;
    Shape* e = edge.Clone(&allocator);
    ASSERT_NE(e, nullptr);
    EXPECT_TRUE(static_cast<tumble::EdgeShape*>(e)->m_hasVertex3);
    EXPECT_EQ(static_cast<tumble::EdgeShape*>(e)->m_vertex3, Vec2(2, 1));

    Shape* ch = nullptr;
    {
        const Vec2 vs[] = {{0, 0}, {1, 0}, {1, 1}};
        tumble::ChainShape chain;
        ASSERT_TRUE(chain.CreateLoop(vs, 3));
        chain.m_vertices[0] = chain.m_vertices[0]; // the original goes away below; the clone must not share
        ch = chain.Clone(&allocator);
        ASSERT_NE(ch, nullptr);
        EXPECT_NE(static_cast<tumble::ChainShape*>(ch)->m_vertices, chain.m_vertices);
    }
    auto* clonedChain = static_cast<tumble::ChainShape*>(ch);
    EXPECT_EQ(clonedChain->GetChildCount(), 3);
    EXPECT_EQ(clonedChain->m_vertices[3], Vec2(0, 0));
    tumble::EdgeShape child;
    clonedChain->GetChildEdge(&child, 2);
    EXPECT_EQ(child.m_vertex3, Vec2(1, 0));

    Destroy<tumble::CircleShape>(c, &allocator);
    Destroy<tumble::PolygonShape>(p, &allocator);
    Destroy<tumble::EdgeShape>(e, &allocator);
    Destroy<tumble::ChainShape>(ch, &allocator); // frees the vertex array too (checked by ASan)
}

} // namespace
